// The consumer's program: uses the installed headers for real where they exist, and fails loudly.
#include <cstddef>
#include <cstdio>

#if __has_include(<wolfpack/lie/so3.hpp>)
#include <wolfpack/lie/so3.hpp>
#define WOLFPACK_CONSUMER_HAS_SO3 1
#endif

std::size_t driveWithPlugins();  // plugins.cpp
bool ceresLibraryWorks();         // ceres.cpp
bool motionLibraryWorks();        // motion.cpp
bool ioLibraryWorks();            // io.cpp

int main() {
  std::printf("consumer built against the installed wolfpack %s\n", WOLFPACK_CONSUMER_VERSION);
  const std::size_t keyframes = driveWithPlugins();
  std::printf("a Problem from the installed odometry and absolute plugins made %zu keyframes\n", keyframes);
  if (keyframes < 2) return 1;
  if (!ceresLibraryWorks()) return 1;
  std::printf("the installed wolfpack::ceres library links and runs\n");
  if (!motionLibraryWorks()) return 1;
  std::printf("the installed wolfpack::motion library links and runs\n");
  if (!ioLibraryWorks()) return 1;
  std::printf("the installed wolfpack::io library links and runs\n");
#ifdef WOLFPACK_CONSUMER_HAS_SO3
  using wolfpack::lie::SO3d;
  const SO3d::Tangent tau(0.1, -0.2, 0.3);
  const SO3d R = SO3d::exp(tau);
  const double err = (R.log() - tau).norm();
  std::printf("SO3 exp/log round trip error %.3g\n", err);
  if (!(err < 1e-12)) return 1;
#else
  std::printf("no lie/so3.hpp installed yet: only the headers' compilation was checked\n");
#endif
  return 0;
}
