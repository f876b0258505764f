// wolfpack::io: the file readers' and writers' code, compiled once (io/detail/io_inline.hpp). One TU:
// each header defines its functions wherever it is included here, so two TUs would define them twice.
#define WOLFPACK_IO_BUILDING
#include <wolfpack/io/euroc.hpp>
#include <wolfpack/io/g2o.hpp>
#include <wolfpack/io/mrclam.hpp>
#include <wolfpack/io/position_fixes.hpp>
#include <wolfpack/io/tum.hpp>
#include <wolfpack/io/victoria_park.hpp>
