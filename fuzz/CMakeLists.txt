# libFuzzer harnesses (docs/fuzzing.md). Configured with -DHYDROMECH_FUZZ=ON and clang;
# the top-level CMakeLists.txt then instruments every library with
# -fsanitize=fuzzer-no-link,address,undefined. Build only these targets:
#   cmake --build build-fuzz -j1 --target hydromech_fuzzers
function(hydromech_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name} PRIVATE HYDROMECH_FUZZ_BASE_DIR="${CMAKE_SOURCE_DIR}/examples")
  add_dependencies(hydromech_fuzzers ${name})
endfunction()

add_custom_target(hydromech_fuzzers)
hydromech_fuzzer(netlist_loader_fuzzer hydromech_netlists hydromech_components)
hydromech_fuzzer(expression_fuzzer hydromech_netlists)
hydromech_fuzzer(units_fuzzer hydromech_core)
