# The Python module `hydromech` (docs/python.md): one pybind11 extension over the libraries the
# CLI links. The static libraries it links are compiled position independent for it.
set(PYTHON_EXECUTABLE ${HYDROMECH_PYTHON3} CACHE FILEPATH "the Python of the module (Debian's /usr/bin/python3)")
find_package(pybind11 CONFIG REQUIRED)
execute_process(COMMAND ${PYTHON_EXECUTABLE} -c "import sys; print(f'{sys.version_info[0]}.{sys.version_info[1]}')"
                OUTPUT_VARIABLE HYDROMECH_PYTHON_VERSION OUTPUT_STRIP_TRAILING_WHITESPACE)
set(HYDROMECH_PYTHON_INSTALL_DIR lib/python${HYDROMECH_PYTHON_VERSION}/site-packages CACHE STRING
    "where `cmake --install` puts the module, relative to the prefix (add PREFIX/this to PYTHONPATH)")

set_target_properties(hydromech_core hydromech_components hydromech_netlists hydromech_solvers
                      PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # -fPIC lets GCC assume any global function may be interposed, which stops inlining across
  # them; nothing is interposed here, so keep the executables' code as fast as -fPIE made it.
  foreach(lib hydromech_core hydromech_components hydromech_netlists hydromech_solvers)
    target_compile_options(${lib} PRIVATE -fno-semantic-interposition)
  endforeach()
endif()

pybind11_add_module(hydromech_python hydromech_module.cpp linear_api.cpp run_api.cpp settings.cpp)
set_target_properties(hydromech_python PROPERTIES OUTPUT_NAME hydromech
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(hydromech_python PRIVATE hydromech_solvers hydromech_netlists hydromech_components)
hydromech_relative_to_prefix(HYDROMECH_MODULE_TO_LIBRARY ${HYDROMECH_PYTHON_INSTALL_DIR}
                             ${HYDROMECH_INSTALL_NETLISTS}/library)
target_compile_definitions(hydromech_python PRIVATE HYDROMECH_MODULE_TO_LIBRARY="${HYDROMECH_MODULE_TO_LIBRARY}"
                                                    HYDROMECH_VERSION="${PROJECT_VERSION}")
install(TARGETS hydromech_python LIBRARY DESTINATION ${HYDROMECH_PYTHON_INSTALL_DIR})
