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

# Python checks run by Debian's interpreter (/usr/bin/python3 has python3-jsonschema; a pyenv
# python3 first on PATH may not).
find_program(HYDROMECH_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
find_program(HYDROMECH_PYTHON3 NAMES python3)
add_test(NAME NetlistSchema.ValidatesEveryNetlistAndRejectsMistakes
         COMMAND ${HYDROMECH_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/netlists/schema_test.py $<TARGET_FILE:hydromech>
                 ${CMAKE_SOURCE_DIR})
add_test(NAME Docs.LinksStayInTheRepository
         COMMAND ${HYDROMECH_PYTHON3} ${CMAKE_SOURCE_DIR}/tests/docs/links_test.py ${CMAKE_SOURCE_DIR})
