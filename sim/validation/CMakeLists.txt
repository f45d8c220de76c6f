# The validation of the element level against the reduced models: plan, runs, cases, metrics, report.
pushbelt_folder_library(pb_validation DEPS pb_run pb_scenario pb_core yaml-cpp)
