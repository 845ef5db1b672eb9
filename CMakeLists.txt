cmake_minimum_required(VERSION 3.25)
project(hydromech VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_compile_options(-Wall -Wextra -Wno-unused-parameter -Wno-missing-field-initializers)

option(HYDROMECH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(HYDROMECH_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# libFuzzer harnesses in fuzz/ (docs/fuzzing.md): clang only; instruments every target with
# coverage, AddressSanitizer and UndefinedBehaviorSanitizer (findings abort).
option(HYDROMECH_FUZZ "Build the libFuzzer harnesses (clang only)" OFF)
if(HYDROMECH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HYDROMECH_FUZZ=ON needs clang (libFuzzer): CC=clang-14 CXX=clang++-14 cmake ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -gline-tables-only)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian 12 packages: libsundials-dev, libsuitesparse-dev, libeigen3-dev, nlohmann-json3-dev.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
find_library(BTF_LIBRARY btf REQUIRED)
find_library(SUNDIALS_IDAS NAMES sundials_idas REQUIRED)  # IDAS: IDA with forward sensitivities (solvers/sensitivity.hpp); not both, their symbols clash
find_library(SUNDIALS_KINSOL NAMES sundials_kinsol REQUIRED)
find_library(SUNDIALS_NVECSERIAL NAMES sundials_nvecserial REQUIRED)
find_library(SUNDIALS_SUNLINSOLKLU NAMES sundials_sunlinsolklu REQUIRED)
find_library(SUNDIALS_SUNMATRIXSPARSE NAMES sundials_sunmatrixsparse REQUIRED)
find_library(SUNDIALS_GENERIC NAMES sundials_generic)
find_package(nlohmann_json 3.10 REQUIRED)
# gperftools' tcmalloc for the programs (libgoogle-perftools-dev): loading a large netlist
# allocates and frees millions of small blocks (the parsed document, names, the instances),
# where glibc's allocator spends a third of the load in its bins; with tcmalloc the
# 1e5-node chain loads and runs 15-25 % faster (docs/performance.md). Not under the
# sanitizers, which bring their own allocator; never in the Python module.
set(HYDROMECH_TCMALLOC_DEFAULT ON)
if(HYDROMECH_FUZZ OR CMAKE_BUILD_TYPE STREQUAL "Sanitize")
  set(HYDROMECH_TCMALLOC_DEFAULT OFF)
endif()
option(HYDROMECH_TCMALLOC "Link the programs with tcmalloc_minimal" ${HYDROMECH_TCMALLOC_DEFAULT})
if(HYDROMECH_TCMALLOC)
  find_library(TCMALLOC_MINIMAL_LIBRARY tcmalloc_minimal REQUIRED)
endif()
# The allocator of a program target (the CLI and the scale benchmark), with its system
# memory in transparent huge pages (solvers/cli/huge_pages.cpp).
function(hydromech_use_tcmalloc target)
  if(HYDROMECH_TCMALLOC)
    target_sources(${target} PRIVATE ${CMAKE_SOURCE_DIR}/solvers/cli/huge_pages.cpp)
    target_link_libraries(${target} PRIVATE ${TCMALLOC_MINIMAL_LIBRARY})
  endif()
endfunction()
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

add_library(hydromech_core STATIC
  core/component.cpp
  core/network.cpp
  core/reduction.cpp
  core/suggest.cpp
  core/units.cpp)
target_include_directories(hydromech_core PUBLIC ${CMAKE_SOURCE_DIR} ${KLU_INCLUDE_DIR})
target_link_libraries(hydromech_core PUBLIC ${BTF_LIBRARY})

file(GLOB HYDROMECH_COMPONENT_SOURCES CONFIGURE_DEPENDS components/*.cpp components/*/*.cpp)
add_library(hydromech_components STATIC ${HYDROMECH_COMPONENT_SOURCES})
target_link_libraries(hydromech_components PUBLIC hydromech_core Eigen3::Eigen)
# Every component includes core/component.hpp (the dual numbers, the declarations, the
# views): parsed once for the ~60 component files instead of once each.
target_precompile_headers(hydromech_components PRIVATE core/component.hpp)

add_library(hydromech_netlists STATIC
  netlists/catalog.cpp
  netlists/expression.cpp
  netlists/fit_spec.cpp
  netlists/json_access.cpp
  netlists/library_dir.cpp
  netlists/loader.cpp
  netlists/metric_specs.cpp
  netlists/result_columns.cpp
  netlists/schema.cpp
  netlists/sweep_spec.cpp)
target_link_libraries(hydromech_netlists PUBLIC hydromech_core PRIVATE nlohmann_json::nlohmann_json)

file(GLOB HYDROMECH_SOLVER_SOURCES CONFIGURE_DEPENDS solvers/*.cpp solvers/results/*.cpp solvers/sweep/*.cpp
  solvers/fit/*.cpp)
add_library(hydromech_solvers STATIC ${HYDROMECH_SOLVER_SOURCES})
target_link_libraries(hydromech_solvers PUBLIC hydromech_core hydromech_netlists Eigen3::Eigen
  ${SUNDIALS_IDAS} ${SUNDIALS_KINSOL} ${SUNDIALS_SUNLINSOLKLU} ${SUNDIALS_SUNMATRIXSPARSE}
  ${SUNDIALS_NVECSERIAL} ${KLU_LIBRARY} ${BTF_LIBRARY})
if(SUNDIALS_GENERIC)
  target_link_libraries(hydromech_solvers PUBLIC ${SUNDIALS_GENERIC})
endif()
# Parameter estimation (solvers/fit, docs/fitting.md): Ceres Solver (Debian libceres-dev).
find_package(Ceres REQUIRED)
target_link_libraries(hydromech_solvers PUBLIC Ceres::ceres)
# Result files (solvers/results, docs/results.md): HDF5 (Debian libhdf5-dev, serial) and
# MAT v5/v7.3 (libmatio-dev, through pkg-config).
enable_language(C)  # FindHDF5 checks its C compiler wrapper
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
target_link_libraries(hydromech_solvers PUBLIC hdf5::hdf5 PRIVATE PkgConfig::MATIO)
# Sweeps across the ranks of an MPI job (solvers/sweep/mpi, docs/sweeps.md): Debian
# libopenmpi-dev; without it `hydromech sweep` runs its threads in one process.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  target_sources(hydromech_solvers PRIVATE solvers/sweep/mpi/mpi_distribution.cpp)
  target_link_libraries(hydromech_solvers PUBLIC MPI::MPI_CXX)
  target_compile_definitions(hydromech_solvers PUBLIC HYDROMECH_MPI=1)
endif()

file(GLOB HYDROMECH_CLI_SOURCES CONFIGURE_DEPENDS solvers/cli/*.cpp)
list(FILTER HYDROMECH_CLI_SOURCES EXCLUDE REGEX "huge_pages\\.cpp$")  # with tcmalloc only (above)
add_executable(hydromech ${HYDROMECH_CLI_SOURCES})
target_link_libraries(hydromech PRIVATE hydromech_solvers hydromech_netlists hydromech_components)
hydromech_use_tcmalloc(hydromech)

# Install and relocation (docs/python.md, "Install"): the binary, the Python module, the
# netlists and the docs under a prefix; the binary finds the subcircuit library from its own
# location (netlists/library_dir.hpp), so an installed prefix may be moved.
include(GNUInstallDirs)
set(HYDROMECH_INSTALL_NETLISTS ${CMAKE_INSTALL_DATADIR}/hydromech/netlists)
function(hydromech_relative_to_prefix out from to)  # relative path between two install dirs
  foreach(d from to)
    if(NOT IS_ABSOLUTE "${${d}}")
      set(${d} "${CMAKE_INSTALL_PREFIX}/${${d}}")
    endif()
  endforeach()
  file(RELATIVE_PATH rel "${from}" "${to}")
  set(${out} "${rel}" PARENT_SCOPE)
endfunction()
hydromech_relative_to_prefix(HYDROMECH_BIN_TO_LIBRARY ${CMAKE_INSTALL_BINDIR} ${HYDROMECH_INSTALL_NETLISTS}/library)
set_source_files_properties(netlists/library_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS HYDROMECH_SOURCE_LIBRARY="${CMAKE_SOURCE_DIR}/netlists/library")
set_source_files_properties(solvers/cli/library_dir.cpp PROPERTIES
  COMPILE_DEFINITIONS HYDROMECH_BIN_TO_LIBRARY="${HYDROMECH_BIN_TO_LIBRARY}")
install(TARGETS hydromech RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY netlists/library netlists/plant DESTINATION ${HYDROMECH_INSTALL_NETLISTS})
file(GLOB HYDROMECH_NETLIST_FILES CONFIGURE_DEPENDS netlists/*.json)
install(FILES ${HYDROMECH_NETLIST_FILES} DESTINATION ${HYDROMECH_INSTALL_NETLISTS})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The Python module `hydromech` (python/, docs/python.md): pybind11 and numpy of Debian's
# /usr/bin/python3. On by default when they are found; off in the libFuzzer build (its
# instrumentation needs the fuzzer runtime, which python3 does not load).
find_program(HYDROMECH_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(HYDROMECH_PYTHON3 NAMES python3)
set(HYDROMECH_PYTHON_FOUND OFF)
if(HYDROMECH_PYTHON3 AND NOT HYDROMECH_FUZZ)
  execute_process(COMMAND ${HYDROMECH_PYTHON3} -c "import numpy" RESULT_VARIABLE numpy_missing
                  OUTPUT_QUIET ERROR_QUIET)
  find_file(HYDROMECH_PYBIND11_CONFIG pybind11Config.cmake PATH_SUFFIXES lib/cmake/pybind11 share/cmake/pybind11)
  if(numpy_missing EQUAL 0 AND HYDROMECH_PYBIND11_CONFIG)
    set(HYDROMECH_PYTHON_FOUND ON)
  endif()
endif()
option(HYDROMECH_PYTHON "Build the Python module (pybind11, numpy)" ${HYDROMECH_PYTHON_FOUND})
if(HYDROMECH_PYTHON)
  add_subdirectory(python)
endif()

# The hand-written reduced brake model (validation oracle and performance baseline).
find_library(SUNDIALS_CVODE NAMES sundials_cvode REQUIRED)
find_library(SUNDIALS_SUNLINSOLDENSE NAMES sundials_sunlinsoldense REQUIRED)
find_library(SUNDIALS_SUNMATRIXDENSE NAMES sundials_sunmatrixdense REQUIRED)
add_library(hydromech_reference STATIC benchmarks/reference/reduced_brake_reference.cpp)
target_include_directories(hydromech_reference PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hydromech_reference PUBLIC ${SUNDIALS_CVODE} ${SUNDIALS_SUNLINSOLDENSE}
  ${SUNDIALS_SUNMATRIXDENSE} ${SUNDIALS_NVECSERIAL})
if(SUNDIALS_GENERIC)
  target_link_libraries(hydromech_reference PUBLIC ${SUNDIALS_GENERIC})
endif()

# Seeded random variations of the netlists (issue 9, item 6): build/bin/stress_random and
# the robustness test of solver_tests.
add_library(hydromech_stress STATIC benchmarks/stress/variations.cpp)
target_include_directories(hydromech_stress PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(hydromech_stress PUBLIC hydromech_solvers hydromech_netlists hydromech_components)

if(HYDROMECH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HYDROMECH_FUZZ)
  add_subdirectory(fuzz)
endif()
if(HYDROMECH_BUILD_BENCHMARKS)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_subdirectory(benchmarks)
  endif()
endif()
