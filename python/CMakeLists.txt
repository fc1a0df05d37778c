# The Python module `stylephase` (docs/python.md): stylephase/__init__.py and the pybind11
# extension stylephase/_core, laid out in ${CMAKE_CURRENT_BINARY_DIR} so that
#   PYTHONPATH=build/python /usr/bin/python3 -c "import stylephase"
# works from the build tree; installed into the prefix's site-packages.
pybind11_add_module(stylephase_python MODULE module.cc)
set_target_properties(stylephase_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/stylephase)
target_link_libraries(stylephase_python PRIVATE stylephase_app)
target_compile_options(stylephase_python PRIVATE -Wall -Wextra -Wno-unused-parameter)

set(STYLEPHASE_PY_SOURCES stylephase/__init__.py)
foreach(f ${STYLEPHASE_PY_SOURCES})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/${f} ${CMAKE_CURRENT_BINARY_DIR}/${f} COPYONLY)
endforeach()

# site-packages under the prefix, relative (the install stays relocatable): lib/python3.X/site-packages
execute_process(
  COMMAND ${Python_EXECUTABLE} -c
    "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', vars={'platbase': '', 'base': ''}).lstrip('/'))"
  OUTPUT_VARIABLE STYLEPHASE_PYTHON_SITE OUTPUT_STRIP_TRAILING_WHITESPACE)
set(STYLEPHASE_INSTALL_PYTHONDIR ${STYLEPHASE_PYTHON_SITE} CACHE STRING
    "where `cmake --install` puts the stylephase package, relative to the prefix")
install(TARGETS stylephase_python LIBRARY DESTINATION ${STYLEPHASE_INSTALL_PYTHONDIR}/stylephase COMPONENT python)
install(FILES ${STYLEPHASE_PY_SOURCES} DESTINATION ${STYLEPHASE_INSTALL_PYTHONDIR}/stylephase COMPONENT python)
