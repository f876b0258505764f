#!/usr/bin/env bash
# The README's two commands, on a fresh Debian 12 machine, as root (or with sudo), from the repo root:
#
#   bash .ci/setup.sh example   # (a) install the Debian packages, configure, build, run the main example
#   bash .ci/setup.sh test      # (b) the same set-up, then build and run the whole test suite:
#                               #     build/ (Release) and build-sanitize/ (the unit tests, ASan + UBSan)
#
# Package installation is the README's
#   apt-get update && apt-get install -y cmake ninja-build g++ time libeigen3-dev libceres-dev libsuitesparse-dev \
#     catch2 nlohmann-json3-dev libbenchmark-dev gcc-arm-none-eabi libnewlib-arm-none-eabi \
#     libstdc++-arm-none-eabi-newlib qemu-system-arm
# (and for (b) clang libclang-rt-14-dev), and is skipped when every package is already installed (so
# the command also works offline then).
#
# Environment (all optional): WOLFPACK_BUILD_DIR (default: build), WOLFPACK_JOBS (default: nproc),
# WOLFPACK_TIMINGS (a file that gets one "<step> <seconds>" line per step; .ci/run reads it),
# WOLFPACK_TU_TIMES_DIR (a folder whose release.txt and sanitize.txt get one "<CPU s> <peak MB> <object>"
# line per compile of each tree: CMake's WOLFPACK_TU_TIMES; .ci/run prints the slowest).
# .ci/run runs command (b) exactly as the README writes it.
set -euo pipefail

MAIN_EXAMPLE=imu_gnss  # the README's main example (examples/<name>.cpp or examples/<name>/<name>.cpp): change it here, nowhere else

PACKAGES=(cmake ninja-build g++ time libeigen3-dev libceres-dev libsuitesparse-dev catch2 nlohmann-json3-dev libbenchmark-dev
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib qemu-system-arm)
TEST_PACKAGES=(clang libclang-rt-14-dev)  # (b) only: the sanitize tree's compiler and its sanitizer runtimes

usage() { echo "usage: bash .ci/setup.sh example|test" >&2; exit 2; }
[ $# -eq 1 ] || usage
mode=$1
case "$mode" in example | test) ;; *) usage ;; esac

cd "$(dirname "${BASH_SOURCE[0]}")/.."
build=${WOLFPACK_BUILD_DIR:-build}
jobs=${WOLFPACK_JOBS:-$(nproc)}

# timed <step> <command...>: runs it, prints and records its wall time.
timed() {
  local step=$1 t0 t1 secs
  shift
  echo "==> $step: $*"
  t0=$(date +%s.%N)
  "$@"
  t1=$(date +%s.%N)
  secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
  echo "<== $step: ${secs} s"
  if [ -n "${WOLFPACK_TIMINGS:-}" ]; then echo "$step $secs" >>"$WOLFPACK_TIMINGS"; fi
}

install_packages() {
  local missing=() p sudo=()
  local wanted=("${PACKAGES[@]}")
  if [ "$mode" = test ]; then wanted+=("${TEST_PACKAGES[@]}"); fi
  for p in "${wanted[@]}"; do
    [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" = "install ok installed" ] || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "all ${#wanted[@]} Debian packages are installed"
    return
  fi
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "installing ${missing[*]} needs root (or sudo)" >&2; exit 1; }
    sudo=(sudo)
  fi
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "${missing[@]}" </dev/null
}

timed "$mode.packages" install_packages

# Ninja: a target's objects compile while the libraries it links are still building (Make's targets
# wait for each other whole: the examples' programs and tests sat behind imu_gnss_estimator.cpp, the
# Release tree's slowest TU). A tree configured before keeps its generator.
if [ -z "${CMAKE_GENERATOR:-}" ]; then
  cached=$(sed -n 's/^CMAKE_GENERATOR:INTERNAL=//p' "$build/CMakeCache.txt" 2>/dev/null || true)
  export CMAKE_GENERATOR=${cached:-Ninja}
fi

if [ "$mode" = example ]; then
  [ -f "examples/$MAIN_EXAMPLE.cpp" ] || [ -f "examples/$MAIN_EXAMPLE/$MAIN_EXAMPLE.cpp" ] ||
    { echo "the main example examples/$MAIN_EXAMPLE(.cpp|/$MAIN_EXAMPLE.cpp) does not exist" >&2; exit 1; }
  timed example.configure cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DWOLFPACK_BUILD_EXAMPLES=ON
  timed example.build cmake --build "$build" -j "$jobs" --target "$MAIN_EXAMPLE"
  timed example.run "$build/examples/$MAIN_EXAMPLE"
else
  # Two trees, each test compiled once. $build (Release, what users build): the library, the
  # examples with their tests and runs, the benchmarks, every public header alone, the installed
  # package, the firmware. $build-sanitize: the unit tests (tests/<layer>/, plugins/*/tests/) under
  # AddressSanitizer + UndefinedBehaviorSanitizer, asserts on, every Jacobian against numeric and
  # autodiff. UBSan traps (WOLFPACK_UBSAN_TRAP, CMakeLists.txt: 13 % less compile; a trap's stack
  # and file:line come from ASan's handle_sigill). -O0: the compile is the cost (the whole tree under
  # clang: 428 s of CPU at -O0, 919 s at -Og), except for the three test executables whose runs
  # are ~10x slower at -O0, which stay at -Og (LONG_RUNS, cmake/WolfpackTesting.cmake). -g1: line
  # tables only, so reports still name file:line, at 0.57x the compile time of -g. clang 14 builds
  # it (GCC 12 the Release tree, so both compilers build the library): side by side, 9.5 % less CPU
  # than GCC's over the same 23 unity TUs and half the peak memory (README.md "Sanitizers").
  tu_times=${WOLFPACK_TU_TIMES_DIR:+$WOLFPACK_TU_TIMES_DIR/release.txt}
  timed test.configure cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DWOLFPACK_BUILD_TESTS=ON \
    -DWOLFPACK_UNIT_TESTS=OFF -DWOLFPACK_BUILD_EXAMPLES=ON -DWOLFPACK_BUILD_BENCHMARKS=ON \
    -DWOLFPACK_FIRMWARE_CHECKS=ON "-DWOLFPACK_TU_TIMES=${tu_times}"
  tu_times=${WOLFPACK_TU_TIMES_DIR:+$WOLFPACK_TU_TIMES_DIR/sanitize.txt}
  timed unit.configure cmake -S . -B "$build-sanitize" -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-O0 -g1" -DWOLFPACK_TEST_LONG_RUN_FLAGS=-Og \
    -DWOLFPACK_SANITIZE=address,undefined -DWOLFPACK_UBSAN_TRAP=ON -DWOLFPACK_BUILD_TESTS=ON -DWOLFPACK_UNIT_TESTS=ON \
    -DWOLFPACK_BUILD_EXAMPLES=OFF -DWOLFPACK_BUILD_BENCHMARKS=OFF -DWOLFPACK_FIRMWARE_CHECKS=OFF \
    -DWOLFPACK_CHECK_HEADERS=OFF "-DWOLFPACK_TU_TIMES=${tu_times}"
  export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:handle_sigill=1}
  export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1}

  # One tree after the other: side by side (4 compiles on 2 cores) the builds took 1847 s of wall
  # time against 336 + 1039 s one after the other, each TU ~40 % more CPU (Release 757 s against 515,
  # sanitized 2544 against 2035).
  timed test.build cmake --build "$build" -j "$jobs"
  timed test.ctest ctest --test-dir "$build" --output-on-failure -j "$jobs"
  timed unit.build cmake --build "$build-sanitize" -j "$jobs"
  timed unit.ctest ctest --test-dir "$build-sanitize" --output-on-failure -j "$jobs" -LE install
fi
