# SPDX-License-Identifier: MIT
# libFuzzer harnesses; configured only by the `fuzz` preset (clang, -fsanitize=fuzzer).
add_executable(fuzz_scenario fuzz_scenario.cc)
target_link_libraries(fuzz_scenario PRIVATE b720_sim)
add_executable(fuzz_tables fuzz_tables.cc)
target_link_libraries(fuzz_tables PRIVATE b720_tables)
foreach(t fuzz_scenario fuzz_tables)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
