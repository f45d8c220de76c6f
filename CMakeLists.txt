cmake_minimum_required(VERSION 3.20)
project(pushbelt VERSION 0.1.0 LANGUAGES C CXX)

# C++20 everywhere, release build by default: the simulator is useless at -O0.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
option(PUSHBELT_NATIVE "Optimise for the build machine's CPU" ON)
if(PUSHBELT_NATIVE)
  add_compile_options($<$<CONFIG:Release>:-march=native>)
endif()
# No fast-math: results must be reproducible and NaN checks must work.
add_compile_options(-Wall -Wextra -Wno-unused-parameter -ffp-contract=off)
# GCC 12 false positives inside libstdc++ and yaml-cpp headers.
add_compile_options(-Wno-restrict -Wno-dangling-pointer)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module (sim/python) links the project's static libraries into a shared object, so
# they are built position-independent; -fno-semantic-interposition keeps GCC inlining across
# functions as in the executable. `make test-sanitize` turns the module off (an ASan-instrumented
# module cannot load into a plain python).
option(PUSHBELT_PYTHON "Build the Python module into build/python" ON)
if(PUSHBELT_PYTHON)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED)
find_package(MPI REQUIRED COMPONENTS CXX)
find_package(PNG REQUIRED)
# results.h5 (sim/core/hdf5_file.hpp): Debian's serial HDF5 through its C API.
find_package(HDF5 REQUIRED COMPONENTS C)
# The Python module (sim/python) is built for Debian's /usr/bin/python3, the one python3-numpy
# and python3-h5py belong to, whatever python3 comes first on PATH.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)
find_package(assimp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Convex pieces and their GJK/EPA (contact/convex_piece.hpp): Debian's double-precision Bullet.
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)

include(cmake/pushbelt.cmake)

# One library per folder; a folder's path says what it owns.
add_subdirectory(contact)
add_subdirectory(pulleys)
add_subdirectory(belt)
add_subdirectory(sim)
add_subdirectory(render)

# The single executable, built to build/pushbelt.
add_executable(pushbelt sim/cli/main.cpp)
target_link_libraries(pushbelt PRIVATE pb_cli)
set_target_properties(pushbelt PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# `cmake --install build --prefix P`: P/bin/pushbelt, its scenarios, meshes and plotting scripts in
# P/share/pushbelt (where the program looks for its scripts), the documentation in P/share/doc/pushbelt.
include(GNUInstallDirs)
install(TARGETS pushbelt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pushbelt/assets)
install(PROGRAMS scripts/plot_csv.py scripts/validation_plots.py DESTINATION ${CMAKE_INSTALL_DATADIR}/pushbelt/scripts)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The scenes the tests and the benchmarks share.
add_subdirectory(tests/support)

option(PUSHBELT_TESTS "Build the test suite" ON)
if(PUSHBELT_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

option(PUSHBELT_BENCH "Build the benchmarks" ON)
if(PUSHBELT_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
