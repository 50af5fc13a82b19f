# Cross-module tests: the command line as a user runs it.
add_executable(phong_cli_tests cli_test.cpp)
target_link_libraries(phong_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(phong_cli_tests PRIVATE
  PHONG_EXE="$<TARGET_FILE:phong>"
  PHONG_TEST_SCENES="${CMAKE_CURRENT_SOURCE_DIR}/scenes")
add_dependencies(phong_cli_tests phong)
phong_set_warnings(phong_cli_tests)
gtest_discover_tests(phong_cli_tests DISCOVERY_TIMEOUT 30)
