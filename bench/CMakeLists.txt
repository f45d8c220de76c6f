# Google Benchmark programs; `make bench` runs them and writes build/bench/*.json.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${sources})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE pb_scenes benchmark::benchmark)
  # For the assets a benchmark reads (the crowned block's pieces).
  target_compile_definitions(${name} PRIVATE PUSHBELT_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
