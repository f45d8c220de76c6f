# The scenes tests and benchmarks share (built also without the tests, for `make bench`).
add_library(pb_scenes STATIC scenes.cpp)
target_link_libraries(pb_scenes PUBLIC pb_scenario pb_engine)
