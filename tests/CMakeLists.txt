# One test executable per folder, sources mirroring the library (contact/friction.cpp ->
# tests/contact/friction_test.cpp), plus tests/validation for physics cases.
include(GoogleTest)
function(pushbelt_test_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
  if(sources)
    add_executable(test_${folder} ${sources})
    target_link_libraries(test_${folder} PRIVATE pb_cli GTest::gtest GTest::gtest_main)
    target_compile_definitions(test_${folder} PRIVATE
      PUSHBELT_BINARY="$<TARGET_FILE:pushbelt>"
      PUSHBELT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    add_dependencies(test_${folder} pushbelt)
    # ctest runs tests side by side, one per core: each test one OpenMP thread, or the teams
    # oversubscribe the cores and spin at their barriers (tests that need threads set them).
    gtest_discover_tests(test_${folder} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${folder} ENVIRONMENT OMP_NUM_THREADS=1)
  endif()
endfunction()
foreach(folder contact pulleys belt sim render validation)
  pushbelt_test_folder(${folder})
endforeach()
