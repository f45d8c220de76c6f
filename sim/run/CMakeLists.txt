# The run loop, the files of a run directory (one place owns each file's columns), the shift experiment.
pushbelt_folder_library(pb_run DEPS pb_scenario pb_engine pb_core yaml-cpp)
# The version results.h5 names as the program that wrote it.
target_compile_definitions(pb_run PRIVATE PUSHBELT_VERSION="${PROJECT_VERSION}")
