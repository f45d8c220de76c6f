# Scenario files and their schema, the reduced models' parameters, and the translation of a
# Scenario into the engine's Model.
pushbelt_folder_library(pb_scenario DEPS pb_engine pb_core yaml-cpp)
pushbelt_embed_text(pb_scenario ${CMAKE_SOURCE_DIR}/assets/scenarios/p811.yaml reference_scenario)
