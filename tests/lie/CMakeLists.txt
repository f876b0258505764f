# lie/: the group laws, every Jacobian (numeric + autodiff through ceres::Jet), Map views, explicit
# instantiation of every class template (double, float), the shared Jacobian checker itself, and the
# headers' "Minimal use" blocks (doc_snippets_test.cpp).
set(_lie_libs "")
if(TARGET Ceres::ceres)
  set(_lie_sources laws_test.cpp jacobians_test.cpp instantiation_test.cpp doc_snippets_test.cpp)
  set(_lie_libs Ceres::ceres)
else()
  message(WARNING "Ceres not found: the lie autodiff cross-checks are not built")
  set(_lie_sources laws_test.cpp instantiation_test.cpp doc_snippets_test.cpp)
endif()
wolfpack_add_test(lie_tests SOURCES ${_lie_sources} LIBS ${_lie_libs})
