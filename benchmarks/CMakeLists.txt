# Google Benchmark programs (Debian's libbenchmark-dev). Built by default, not run by ctest:
#   build/bin/bench_reduced_brake
add_executable(bench_reduced_brake reduced_brake_benchmark.cpp)
target_link_libraries(bench_reduced_brake PRIVATE hydromech_reference hydromech_solvers hydromech_netlists
                      hydromech_components benchmark::benchmark)
target_compile_definitions(bench_reduced_brake PRIVATE HYDROMECH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
