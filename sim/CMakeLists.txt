# Model, Data, the step pipeline, scenario loading, measurement, outputs (pb_sim) and the CLI (pb_cli,
# with the validation report, which drives `pushbelt run` processes and the reduced commands' tables).
file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli.cpp ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/validation_*.cpp)
pushbelt_folder_library(pb_sim EXCLUDE main.cpp cli.cpp "cmd_[^/]*" "validation_[^/]*"
                        DEPS pb_belt pb_pulleys pb_contact yaml-cpp OpenMP::OpenMP_CXX Eigen3::Eigen)
pushbelt_embed_text(pb_sim ${CMAKE_SOURCE_DIR}/assets/scenarios/p811.yaml reference_scenario)
add_library(pb_cli STATIC ${cli_sources})
target_link_libraries(pb_cli PUBLIC pb_render pb_sim CLI11::CLI11)
