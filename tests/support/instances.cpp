// The definitions of the instantiations support/instances.hpp declares.
#define WOLFPACK_TEST_INSTANCE template
#include "support/instances.hpp"
