# Off-screen rendering (OSMesa) of a scene built from (const Model&, const Data&).
pushbelt_folder_library(pb_render DEPS pb_sim PkgConfig::OSMESA PNG::PNG assimp::assimp)
