add_executable(ms_cli_tests test_cli.cpp test_cli_campaign.cpp)
target_link_libraries(ms_cli_tests PRIVATE ms_core nlohmann_json::nlohmann_json GTest::gtest_main ms_warnings)
target_compile_definitions(ms_cli_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}"
                           MS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           MS_CLI="$<TARGET_FILE:manipulator-cli>"
                           MS_VERSION="${PROJECT_VERSION}")
add_dependencies(ms_cli_tests manipulator-cli)
gtest_discover_tests(ms_cli_tests PROPERTIES LABELS "core;cli" DISCOVERY_TIMEOUT 60)

# The CLI's option handling in process (ms::cli::run), without spawning the program.
add_executable(ms_cli_inprocess_tests test_cli_inprocess.cpp)
target_link_libraries(ms_cli_inprocess_tests PRIVATE ms_cli GTest::gtest_main ms_warnings)
target_compile_definitions(ms_cli_inprocess_tests PRIVATE MS_RESOURCE_DIR="${MS_RESOURCE_DIR}"
                           MS_VERSION="${PROJECT_VERSION}")
gtest_discover_tests(ms_cli_inprocess_tests PROPERTIES LABELS "core;cli" DISCOVERY_TIMEOUT 60)
