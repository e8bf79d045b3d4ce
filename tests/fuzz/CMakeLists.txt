# SPDX-License-Identifier: MIT
# libFuzzer harnesses; configured only by the `fuzz` preset (clang, -fsanitize=fuzzer).
add_executable(fuzz_scenario fuzz_scenario.cc)
target_link_libraries(fuzz_scenario PRIVATE b720_output)
add_executable(fuzz_tables fuzz_tables.cc)
target_link_libraries(fuzz_tables PRIVATE b720_tables)
add_executable(fuzz_packets fuzz_packets.cc)
target_link_libraries(fuzz_packets PRIVATE b720_realtime)
foreach(t fuzz_scenario fuzz_tables fuzz_packets)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
