# The simulator's rooms, each its own library, lowest first. A room uses only the rooms below it
# (tests/layering_check.cmake checks every #include against this order):
#   core        CSV, JSON, input errors, the project's scripts
#   engine      Model, Data, the step and its stages, health checks, measurement (reads only Model)
#   scenario    scenario files, the schema, the reduced models' parameters, Scenario -> Model
#   run         the run loop, the files of a run directory (writers and readers), the shift experiment
#   validation  the validation plan, its runs, cases, metrics and report
#   cli         main, the command table, one file per command
#   python      the Python module pushbelt (pybind11): run, Simulation, the reduced models; beside cli, never using it
add_subdirectory(core)
add_subdirectory(engine)
add_subdirectory(scenario)
add_subdirectory(run)
add_subdirectory(validation)
add_subdirectory(cli)
if(PUSHBELT_PYTHON)
  add_subdirectory(python)
endif()
