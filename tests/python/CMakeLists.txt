# tests/python: the Python module's pytest suite (Debian python3-pytest), run by ctest with the module of
# this build tree (PYTHONPATH) and the command it is compared with (MRSC_BINARY).
set(_env "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "MRSC_BINARY=$<TARGET_FILE:mrsc>" "MRSC_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
add_test(NAME "python: pytest tests/python (the module against the command)"
  COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties("python: pytest tests/python (the module against the command)" PROPERTIES LABELS python COST 100 ENVIRONMENT "${_env}")
