# solver/: the Ceres back-end — LieManifold laws and Jacobians for every group and the ambient
# conversion (manifold_test), every motion model's cost function against ceres::GradientChecker and
# the shared checker (motion_cost_test), and real solves: IMU x_j, DiffDrive calibration (solve_test);
# EigenBackend against CeresBackend (eigen_backend_test).
if(TARGET wolfpack::ceres)
  wolfpack_add_test(solver_tests SOURCES manifold_test.cpp motion_cost_test.cpp solve_test.cpp doc_snippets_test.cpp
                    LIBS wolfpack::ceres)
  # solver/eigen/ against solver/ceres/ on the same Problems (both back-ends in one TU: the reference).
  if(TARGET wolfpack::json)
    wolfpack_add_test(eigen_backend_tests SOURCES eigen_backend_test.cpp
                      LIBS wolfpack::ceres wolfpack::json wolfpack::plugin_odometry wolfpack::plugin_range_bearing
                           wolfpack::plugin_absolute)
    target_compile_definitions(eigen_backend_tests PRIVATE WOLFPACK_EXAMPLES_DIR="${PROJECT_SOURCE_DIR}/examples")
  endif()
else()
  message(WARNING "Ceres not found: the solver/ceres tests are not built")
endif()

# solver/tiny/: no Ceres (the fixed-capacity back-end and the IMU + fix window).
wolfpack_add_test(tiny_solver_tests SOURCES tiny_window_test.cpp LONG_RUNS)
