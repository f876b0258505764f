// compile_time_bench: motion_core.cpp header-only, as the firmware (or anything that links only
// wolfpack::wolfpack) compiles it: no WOLFPACK_MOTION_PRECOMPILED, so the IMU's code is instantiated here.
#include "motion_core.cpp"
