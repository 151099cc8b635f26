# Model tests (GoogleTest, no Qt). Unit tests are discovered one ctest entry per test; the
# preset-behaviour suites run as one process each so every preset is simulated once.
include(GoogleTest)

add_executable(heavelab_model_tests
  physics/params_test.cpp
  physics/signal_table_test.cpp
  physics/model_setup_test.cpp
  physics/heave_and_feedforward_test.cpp
  analysis/modal_test.cpp
  analysis/linear_model_test.cpp
  analysis/linear_vs_time_domain_test.cpp
  physics/dynamics_test.cpp
  run/simulation_test.cpp
  analysis/metrics_test.cpp
  io/scenario_test.cpp
  io/scenario_heave_files_test.cpp
  io/csv_writer_test.cpp
  analysis/plausibility_test.cpp
  analysis/psd_test.cpp
  analysis/peak_statistics_test.cpp
  physics/feedforward_spectrum_test.cpp
  io/hostile_input_test.cpp
  run/events_test.cpp
  run/air_bank_isolation_test.cpp
  physics/heave_sensor_test.cpp
  physics/vessel_rao_test.cpp
  physics/heave_record_test.cpp
  run/quiet_events_test.cpp
  run/lanes_test.cpp
  study/study_test.cpp
  study/scatter_test.cpp
  run/snapshot_test.cpp
  training/faults_test.cpp
  training/rig_instruments_test.cpp
  training/scoring_test.cpp
  training/exercises_test.cpp
  training/console_actions_test.cpp
  training/mode_switch_setpoint_test.cpp
  solver/solver_kernels_test.cpp
  solver/cvode_integrator_test.cpp
)
target_link_libraries(heavelab_model_tests PRIVATE heavelab_model GTest::gtest_main)
# only the registry test reads the shipped files (a target-wide define would rebuild every test)
set_source_files_properties(io/scenario_test.cpp PROPERTIES
  COMPILE_DEFINITIONS HEAVELAB_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/resources/scenarios")
set_source_files_properties(study/scatter_test.cpp PROPERTIES
  COMPILE_DEFINITIONS HEAVELAB_SCATTER_DIR="${PROJECT_SOURCE_DIR}/resources/scatter")
heavelab_warnings(heavelab_model_tests)
# NO_PRETTY_VALUES: parameter cases are named by their generator, not by their bytes
gtest_discover_tests(heavelab_model_tests NO_PRETTY_VALUES PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(heavelab_behaviour_tests behaviour/preset_behaviour_test.cpp)
target_link_libraries(heavelab_behaviour_tests PRIVATE heavelab_model GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(heavelab_behaviour_tests PRIVATE HEAVELAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
heavelab_warnings(heavelab_behaviour_tests)
add_test(NAME preset_behaviour COMMAND heavelab_behaviour_tests)
set_tests_properties(preset_behaviour PROPERTIES LABELS behaviour TIMEOUT 600)

add_executable(heavelab_convergence_tests behaviour/convergence_test.cpp)
target_link_libraries(heavelab_convergence_tests PRIVATE heavelab_model GTest::gtest_main)
heavelab_warnings(heavelab_convergence_tests)
add_test(NAME convergence COMMAND heavelab_convergence_tests)
set_tests_properties(convergence PROPERTIES LABELS behaviour TIMEOUT 900)

# 24 000 s of A1 at the model's tolerances (~8 s): the long-run drift check
add_executable(heavelab_long_run_tests run/long_run_drift_test.cpp)
target_link_libraries(heavelab_long_run_tests PRIVATE heavelab_model GTest::gtest_main)
heavelab_warnings(heavelab_long_run_tests)
add_test(NAME long_run_drift COMMAND heavelab_long_run_tests)
set_tests_properties(long_run_drift PROPERTIES LABELS "slow" TIMEOUT 600)


# the floor plan: model layers include only the layers below them, no file directly in model/,
# no source file over 500 lines
add_test(NAME model_layers_and_file_lengths
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P
                 ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
set_tests_properties(model_layers_and_file_lengths PROPERTIES LABELS unit)
