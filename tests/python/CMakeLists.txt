# The Python module's tests: plain unittest files run by Debian's /usr/bin/python3 (the Python the
# module is built for), one ctest per file, label `python`. They find the module in build/python and
# the executable (for cross-checks against the command line) through PUSHBELT_BINARY.
file(GLOB tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
foreach(t ${tests})
  get_filename_component(name ${t} NAME_WE)
  add_test(NAME python_${name} COMMAND ${Python3_EXECUTABLE} -B ${t})
  set_tests_properties(python_${name} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PUSHBELT_BINARY=$<TARGET_FILE:pushbelt>;OMP_NUM_THREADS=1")
endforeach()
