# SPDX-License-Identifier: MIT
add_library(b720_cli STATIC src/cli/coeff_command.cc)
target_include_directories(b720_cli PUBLIC include)
target_link_libraries(b720_cli PUBLIC b720_tables CLI11::CLI11)

add_executable(b720 src/cli/main.cc)
target_link_libraries(b720 PRIVATE b720_cli)
# build/b720, where the README and scenarios expect it.
set_target_properties(b720 PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
