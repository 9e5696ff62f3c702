add_executable(ms_symbolic_tests
  test_simplify.cpp
  test_symbolic_models.cpp
  test_export.cpp
)
target_include_directories(ms_symbolic_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(ms_symbolic_tests PRIVATE ms_symbolic GTest::gtest_main ms_warnings
                      ${CMAKE_DL_LIBS})
target_compile_definitions(ms_symbolic_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
gtest_discover_tests(ms_symbolic_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)
