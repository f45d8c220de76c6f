# Contact laws (pure functions) and contact geometry, shared by the DEM and the reduced models.
pushbelt_folder_library(pb_contact DEPS Eigen3::Eigen assimp::assimp PkgConfig::BULLET)
