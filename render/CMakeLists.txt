# Off-screen rendering (OSMesa) of a scene built from (const Model&, const Data&).
pushbelt_folder_library(pb_render DEPS pb_run pb_scenario pb_engine pb_core PkgConfig::OSMESA PNG::PNG assimp::assimp)
