# Google Benchmark programs (Debian's libbenchmark-dev) and the robustness suite. Built by
# default, not run by ctest:
#   build/bin/bench_reduced_brake
#   build/bin/bench_plant                         (the whole plant against real time)
#   build/bin/bench_scale                         (load and run of a 1e3..1e5-node chain, issue 12)
#   build/bin/stress_random --runs 100 --jobs 2   (a plain program, issue 9 item 6)
#   build/bin/fit_study SPEC.json --seeds N       (the fit over seeds, issue 15)
add_executable(bench_reduced_brake reduced_brake_benchmark.cpp)
target_link_libraries(bench_reduced_brake PRIVATE hydromech_reference hydromech_solvers hydromech_netlists
                      hydromech_components benchmark::benchmark)
target_compile_definitions(bench_reduced_brake PRIVATE HYDROMECH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(bench_plant plant_benchmark.cpp)
target_link_libraries(bench_plant PRIVATE hydromech_solvers hydromech_netlists hydromech_components benchmark::benchmark)
target_compile_definitions(bench_plant PRIVATE HYDROMECH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# A plain program: each size in a child process of its own, for its peak memory.
add_executable(bench_scale scale_benchmark.cpp)
target_link_libraries(bench_scale PRIVATE hydromech_solvers hydromech_netlists hydromech_components)
hydromech_use_tcmalloc(bench_scale)  # as the CLI

find_package(Threads REQUIRED)
add_executable(stress_random stress_random.cpp)
target_link_libraries(stress_random PRIVATE hydromech_stress Threads::Threads)
target_compile_definitions(stress_random PRIVATE HYDROMECH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The fit's study over seeds and its timing (docs/fitting.md): build/bin/fit_study SPEC --seeds N
add_executable(fit_study fit_study.cpp)
target_link_libraries(fit_study PRIVATE hydromech_solvers hydromech_netlists hydromech_components)
