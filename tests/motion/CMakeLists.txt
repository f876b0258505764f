# motion/: every model Jacobian (numeric + autodiff), the pre-integrator (fused = reference, J_Δ_c,
# Monte-Carlo covariance, split/join, queries, bad input), the factor, the combined form (Δ and the
# biases' walk jointly), zero allocations, EuRoC,
# standstill, the rest detector.
set(_motion_sources preintegrator_test.cpp allocation_test.cpp euroc_deadreckoning_test.cpp standstill_test.cpp
                    imu_rest_test.cpp)
set(_motion_libs "")
if(TARGET Ceres::ceres)
  list(APPEND _motion_sources models_test.cpp motion_factor_test.cpp combined_test.cpp)
  set(_motion_libs Ceres::ceres)
else()
  message(WARNING "Ceres not found: the motion Jacobian autodiff cross-checks are not built")
endif()
list(APPEND _motion_sources doc_snippets_test.cpp)  # the headers' "Minimal use" blocks
wolfpack_add_test(motion_tests SOURCES ${_motion_sources} LIBS ${_motion_libs} LONG_RUNS)
