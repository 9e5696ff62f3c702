find_package(benchmark REQUIRED)
add_executable(ms_benchmarks bench_core_vs_kdl.cpp)
target_include_directories(ms_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(ms_benchmarks PRIVATE ms_core ms_kdl_oracle benchmark::benchmark ms_warnings)
target_compile_definitions(ms_benchmarks PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")

add_executable(ms_ik_benchmarks bench_ik_vs_kdl.cpp)
target_include_directories(ms_ik_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
target_link_libraries(ms_ik_benchmarks PRIVATE ms_core ms_kdl_oracle benchmark::benchmark ms_warnings)
target_compile_definitions(ms_ik_benchmarks PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")

add_executable(ms_design_benchmarks bench_design.cpp)
target_link_libraries(ms_design_benchmarks PRIVATE ms_core benchmark::benchmark ms_warnings)
target_compile_definitions(ms_design_benchmarks PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")

add_executable(ms_workspace_benchmarks bench_workspace.cpp)
target_link_libraries(ms_workspace_benchmarks PRIVATE ms_core benchmark::benchmark ms_warnings)
target_compile_definitions(ms_workspace_benchmarks PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}")
