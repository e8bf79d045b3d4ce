# SPDX-License-Identifier: MIT
include(GoogleTest)

# Generated check points (expected values from the Python reference evaluator).
add_executable(check_points_test ${PROJECT_SOURCE_DIR}/generated/tests/check_points_test.cc)
target_link_libraries(check_points_test PRIVATE b720_tables GTest::gtest_main)
gtest_discover_tests(check_points_test DISCOVERY_MODE PRE_TEST)

# Hand-typed report values, hand computations and linkage products.
add_executable(tables_test
  tables/report_tables_test.cc
  tables/report_formulas_test.cc
  tables/linkages_test.cc
  tables/interpolation_test.cc)
target_link_libraries(tables_test PRIVATE b720_tables GTest::gtest_main)
gtest_discover_tests(tables_test DISCOVERY_MODE PRE_TEST)

add_executable(cli_test cli/coeff_command_test.cc)
target_link_libraries(cli_test PRIVATE b720_cli GTest::gtest_main)
gtest_discover_tests(cli_test DISCOVERY_MODE PRE_TEST)

# The committed generated/ must be exactly what the generator makes from tables/.
add_test(NAME codegen_check
         COMMAND ${B720_PYTHON} -B -m b720gen --check --werror --root ${PROJECT_SOURCE_DIR}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/codegen)
# Generator unit tests and the bad-input corpus.
add_test(NAME codegen_pytest
         COMMAND ${B720_PYTHON} -B -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/codegen/tests
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/codegen)

add_test(NAME cli_coeff_runs COMMAND b720 coeff cl_basic alpha=4 flap=30)
set_tests_properties(cli_coeff_runs PROPERTIES PASS_REGULAR_EXPRESSION "^cl_basic = 0.93 \\[1\\]")
add_test(NAME cli_data_runs COMMAND b720 data)
set_tests_properties(cli_data_runs PROPERTIES PASS_REGULAR_EXPRESSION "estimated")
