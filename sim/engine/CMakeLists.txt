# Model, Data, the step and its stages: reads only the Model, never a Scenario.
pushbelt_folder_library(pb_engine DEPS pb_core pb_belt pb_pulleys pb_contact OpenMP::OpenMP_CXX Eigen3::Eigen)
