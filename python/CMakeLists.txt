# python/: the Python module mrsc (pybind11): python/mrsc/ holds the Python half, _mrsc the compiled one.
# In the build tree PYTHONPATH=build/python finds it; cmake --install puts it in the prefix's site-packages.
# NO_EXTRAS: no link-time optimisation (it only made the link slower; the work is in the static libraries).
pybind11_add_module(_mrsc NO_EXTRAS module.cpp)
target_link_libraries(_mrsc PRIVATE mrsc_api)
# The module only converts arguments and results (pybind11's templates); the work is in the libraries (-O3).
target_compile_options(_mrsc PRIVATE $<$<CONFIG:Release>:-O1>)
set(MRSC_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python/mrsc)
set_target_properties(_mrsc PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${MRSC_PYTHON_BUILD_DIR})
file(MAKE_DIRECTORY ${MRSC_PYTHON_BUILD_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/mrsc/__init__.py ${MRSC_PYTHON_BUILD_DIR}/__init__.py SYMBOLIC)

# lib/pythonX.Y/site-packages under the prefix: what PYTHONPATH (or a virtualenv) points at.
# (pybind11's FindPythonLibsNew names the version PYTHON_VERSION_*, its FindPython mode Python_VERSION_*.)
if(DEFINED Python_VERSION_MAJOR)
  set(_pyver ${Python_VERSION_MAJOR}.${Python_VERSION_MINOR})
else()
  set(_pyver ${PYTHON_VERSION_MAJOR}.${PYTHON_VERSION_MINOR})
endif()
set(MRSC_PYTHON_INSTALL_DIR "lib/python${_pyver}/site-packages"
  CACHE STRING "Where cmake --install puts the Python module mrsc, relative to the prefix")
install(TARGETS _mrsc LIBRARY DESTINATION ${MRSC_PYTHON_INSTALL_DIR}/mrsc)
install(FILES mrsc/__init__.py DESTINATION ${MRSC_PYTHON_INSTALL_DIR}/mrsc)
