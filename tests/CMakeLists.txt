# One test executable per folder, sources mirroring the library (contact/friction.cpp ->
# tests/contact/friction_test.cpp, sim/engine/step.cpp -> tests/sim/engine/...), plus
# tests/validation for physics cases. Each folder links the library it tests and the shared scenes
# (tests/support), so a test build fails when a layer reaches up to a library above it.
include(GoogleTest)
function(pushbelt_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(NOT sources)
    return()
  endif()
  string(REPLACE "/" "_" name ${folder})
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARGN} pb_scenes GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_${name} PRIVATE
    PUSHBELT_BINARY="$<TARGET_FILE:pushbelt>"
    PUSHBELT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(test_${name} pushbelt)
  # ctest runs tests side by side, one per core: each test one OpenMP thread, or the teams
  # oversubscribe the cores and spin at their barriers (tests that need threads set them).
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name} ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

pushbelt_test_folder(contact pb_contact)
pushbelt_test_folder(pulleys pb_pulleys)
pushbelt_test_folder(belt pb_belt)
pushbelt_test_folder(sim/core pb_core)
pushbelt_test_folder(sim/engine pb_engine)
pushbelt_test_folder(sim/scenario pb_scenario)
pushbelt_test_folder(sim/run pb_run)
pushbelt_test_folder(sim/validation pb_validation)
pushbelt_test_folder(sim/cli pb_cli)
pushbelt_test_folder(render pb_render)
pushbelt_test_folder(validation pb_run)

# results.h5 and results.xmf of a real run, read with h5py and an XML parser (Debian's python3).
add_test(NAME results_file_h5 COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/sim/run/results_file_test.py
         $<TARGET_FILE:pushbelt> ${CMAKE_CURRENT_BINARY_DIR}/results_file_test)
set_tests_properties(results_file_h5 PROPERTIES LABELS sim_run ENVIRONMENT OMP_NUM_THREADS=1)

# The layering of the sources: every #include of a project header against the order of the rooms.
add_test(NAME layering COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_check.cmake)
set_tests_properties(layering PROPERTIES LABELS layering)

# The Python module's tests (tests/python), run with Debian's /usr/bin/python3.
if(PUSHBELT_PYTHON)
  add_subdirectory(python)
endif()
