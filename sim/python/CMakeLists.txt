# The Python module `pushbelt` (docs/python.md): pybind11 bindings of the run, the stepping of a
# Simulation and the reduced models, built to build/python/pushbelt*.so for Debian's /usr/bin/python3.
# The target is pb_python (the executable owns the name `pushbelt`); the file is pushbelt.<abi>.so.
# NO_EXTRAS: no LTO of the module against static libraries built without it.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(pb_python MODULE NO_EXTRAS ${sources})
target_link_libraries(pb_python PRIVATE pb_run pb_scenario pb_engine pb_core)
target_include_directories(pb_python PRIVATE ${CMAKE_SOURCE_DIR})
# The static libraries' symbols (Eigen, yaml-cpp, the project's) stay inside the module.
target_link_options(pb_python PRIVATE -Wl,--exclude-libs,ALL)
set_target_properties(pb_python PROPERTIES OUTPUT_NAME pushbelt LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_definitions(pb_python PRIVATE PUSHBELT_VERSION="${PROJECT_VERSION}")
# `cmake --install build --prefix P`: the module where Debian's python3 looks in P
# (P/lib/python3/dist-packages; PYTHONPATH for another prefix).

install(TARGETS pb_python LIBRARY DESTINATION lib/python3/dist-packages)
