# Variator geometry, sheave surfaces and deformation, shafts, actuation, shift models.
pushbelt_folder_library(pb_pulleys DEPS pb_contact Eigen3::Eigen)
