# CSV, JSON, input errors and the project's scripts: what several rooms share.
pushbelt_folder_library(pb_core DEPS HDF5::HDF5)
