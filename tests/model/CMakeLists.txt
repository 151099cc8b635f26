# Model tests (GoogleTest, no Qt). Unit tests are discovered one ctest entry per test; the
# preset-behaviour suites run as one process each so every preset is simulated once.
include(GoogleTest)

add_executable(heavelab_model_tests
  test_params.cpp
  test_setup.cpp
  test_heave_and_feedforward.cpp
  test_modal.cpp
  test_linear_model.cpp
  test_linear_vs_time_domain.cpp
  test_dynamics.cpp
  test_simulation.cpp
  test_metrics.cpp
  test_scenario.cpp
  test_plausibility.cpp
  test_ff_spectrum.cpp
  test_hostile_input.cpp
  test_events.cpp
  test_sensor.cpp
  test_quiet_events.cpp
  test_study.cpp
  test_snapshot.cpp
  test_faults.cpp
  test_rig_instruments.cpp
  test_scoring.cpp
  test_exercises.cpp
  test_solver_kernels.cpp
)
target_link_libraries(heavelab_model_tests PRIVATE heavelab_model GTest::gtest_main)
heavelab_warnings(heavelab_model_tests)
gtest_discover_tests(heavelab_model_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

add_executable(heavelab_behaviour_tests test_behaviour.cpp)
target_link_libraries(heavelab_behaviour_tests PRIVATE heavelab_model GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(heavelab_behaviour_tests PRIVATE HEAVELAB_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
heavelab_warnings(heavelab_behaviour_tests)
add_test(NAME spec_15_5_behaviour COMMAND heavelab_behaviour_tests)
set_tests_properties(spec_15_5_behaviour PROPERTIES LABELS behaviour TIMEOUT 600)

add_executable(heavelab_convergence_tests test_convergence.cpp)
target_link_libraries(heavelab_convergence_tests PRIVATE heavelab_model GTest::gtest_main)
heavelab_warnings(heavelab_convergence_tests)
add_test(NAME convergence COMMAND heavelab_convergence_tests)
set_tests_properties(convergence PROPERTIES LABELS behaviour TIMEOUT 900)

# 24 000 s of A1 at the spec's tolerances (~8 s): the long-run drift check of issue 7
add_executable(heavelab_long_run_tests test_long_run.cpp)
target_link_libraries(heavelab_long_run_tests PRIVATE heavelab_model GTest::gtest_main)
heavelab_warnings(heavelab_long_run_tests)
add_test(NAME long_run_drift COMMAND heavelab_long_run_tests)
set_tests_properties(long_run_drift PROPERTIES LABELS "slow" TIMEOUT 600)

# the memory estimate behind heavelab-cli's prefaulting, against every operator new counted
add_executable(heavelab_metrics_memory_tests test_metrics_memory.cpp)
target_link_libraries(heavelab_metrics_memory_tests PRIVATE heavelab_model GTest::gtest_main)
heavelab_warnings(heavelab_metrics_memory_tests)
gtest_discover_tests(heavelab_metrics_memory_tests PROPERTIES LABELS unit TIMEOUT 120)
