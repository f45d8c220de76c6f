# Block and ring geometry, mass properties, belt assembly, ring forces, reduced belt models.
pushbelt_folder_library(pb_belt DEPS pb_contact pb_pulleys Eigen3::Eigen)
