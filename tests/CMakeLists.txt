find_package(GTest REQUIRED)
include(GoogleTest)

# One test binary per layer keeps link times short on two cores.
function(hydromech_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hydromech_solvers hydromech_netlists hydromech_components GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE HYDROMECH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
                                             HYDROMECH_CLI="$<TARGET_FILE:hydromech>")
  add_dependencies(${name} hydromech)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

file(GLOB CORE_TESTS CONFIGURE_DEPENDS core/*.cpp)
file(GLOB COMPONENT_TESTS CONFIGURE_DEPENDS components/*.cpp)
file(GLOB NETLIST_TESTS CONFIGURE_DEPENDS netlists/*.cpp)
file(GLOB SOLVER_TESTS CONFIGURE_DEPENDS solvers/*.cpp)
hydromech_test(core_tests ${CORE_TESTS})
hydromech_test(component_tests ${COMPONENT_TESTS})
hydromech_test(netlist_tests ${NETLIST_TESTS})
hydromech_test(solver_tests ${SOLVER_TESTS})
target_link_libraries(solver_tests PRIVATE hydromech_stress)

file(GLOB REFERENCE_TESTS CONFIGURE_DEPENDS reference/*.cpp)
hydromech_test(reference_tests ${REFERENCE_TESTS})
target_link_libraries(reference_tests PRIVATE hydromech_reference)

# Python checks run by Debian's interpreter (HYDROMECH_PYTHON3, found in the top-level
# CMakeLists: /usr/bin/python3 has python3-jsonschema and numpy; a pyenv python3 on PATH may not).
add_test(NAME NetlistSchema.ValidatesEveryNetlistAndRejectsMistakes
         COMMAND ${HYDROMECH_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/netlists/schema_test.py $<TARGET_FILE:hydromech>
                 ${CMAKE_SOURCE_DIR})
add_test(NAME Docs.LinksStayInTheRepository
         COMMAND ${HYDROMECH_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/docs/links_test.py ${CMAKE_SOURCE_DIR})
# hydromech sweep through the CLI (tests/solvers/sweep_cli_test.py): SIGKILL and resume,
# mpirun -n 2 against threads, the HDF5 file read back with h5py.
add_test(NAME Sweep.KilledResumedMpiAndHdf5ThroughTheCli
         COMMAND ${HYDROMECH_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/solvers/sweep_cli_test.py $<TARGET_FILE:hydromech>
                 ${CMAKE_SOURCE_DIR})
# The Python module against the CLI (tests/python, docs/python.md).
if(HYDROMECH_PYTHON)
  add_test(NAME Python.ModuleAgreesWithTheCli COMMAND ${HYDROMECH_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py)
  set_tests_properties(Python.ModuleAgreesWithTheCli PROPERTIES ENVIRONMENT
    "PYTHONPATH=$<TARGET_FILE_DIR:hydromech_python>;HYDROMECH_CLI=$<TARGET_FILE:hydromech>;HYDROMECH_SOURCE_DIR=${CMAKE_SOURCE_DIR}")
endif()
# cmake --install into a temporary prefix, moved, then its binary, netlists and module used.
add_test(NAME Install.RelocatedPrefixFindsItsLibrary
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR}
                 $<$<BOOL:${HYDROMECH_PYTHON}>:${HYDROMECH_PYTHON3}>)
set_tests_properties(Install.RelocatedPrefixFindsItsLibrary PROPERTIES ENVIRONMENT "CMAKE=${CMAKE_COMMAND}")
# Result files (tests/solvers/result_files_test.cpp): matio reads the .mat files back, and
# Debian's python3 (with python3-h5py, python3-numpy) the .h5 file; the python3 first on
# PATH may be another one without them.
target_link_libraries(solver_tests PRIVATE PkgConfig::MATIO)
target_compile_definitions(solver_tests PRIVATE HYDROMECH_TEST_PYTHON="${HYDROMECH_PYTHON3}")
