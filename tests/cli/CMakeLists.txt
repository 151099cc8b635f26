# heavelab-cli tests (ctest label "cli"): the built executable is run as a user would run it,
# and its files and messages are checked.
include(GoogleTest)

# Not in the instrumented build (HEAVELAB_FUZZ): tools/sanitizers.sh runs this build's
# heavelab_cli_tests against the instrumented heavelab-cli instead (test preset sanitize-cli,
# $HEAVELAB_CLI), since the sanitizers check the process the tests start, not the tests.
if(NOT HEAVELAB_FUZZ)
  add_executable(heavelab_cli_tests cli_test_util.cpp cli_run_test.cpp cli_sweep_test.cpp cli_sweep_shard_test.cpp
                 cli_sweep_stream_test.cpp
                 cli_info_test.cpp cli_freq_test.cpp cli_compare_test.cpp
                 cli_operability_test.cpp cli_scatter_test.cpp cli_hostile_test.cpp cli_hostile_input_test.cpp
                 cli_score_test.cpp cli_spectra_test.cpp cli_vessel_test.cpp)
  target_link_libraries(heavelab_cli_tests PRIVATE heavelab_cli_core heavelab_model
                        nlohmann_json::nlohmann_json GTest::gtest_main)
  target_compile_definitions(heavelab_cli_tests PRIVATE
    HEAVELAB_CLI_PATH="$<TARGET_FILE:heavelab-cli>"
    HEAVELAB_EXERCISE_DIR="${PROJECT_SOURCE_DIR}/resources/exercises")
  add_dependencies(heavelab_cli_tests heavelab-cli)
  heavelab_warnings(heavelab_cli_tests)
  gtest_discover_tests(heavelab_cli_tests NO_PRETTY_VALUES PROPERTIES LABELS cli TIMEOUT 120)
endif()

# smoke: the binary runs a preset end to end (Drake-style demo-as-test)
add_test(NAME cli_smoke_run_A3 COMMAND heavelab-cli run --preset A3 --t-end 5 --quiet)
set_tests_properties(cli_smoke_run_A3 PROPERTIES LABELS cli)

# the generated documentation tables are current (cmake/docs_tables.cmake)
add_test(NAME cli_docs_tables_current
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:heavelab-cli> -DDOCS=${PROJECT_SOURCE_DIR}/docs
                 -DMODE=check -P ${PROJECT_SOURCE_DIR}/cmake/docs_tables.cmake)
set_tests_properties(cli_docs_tables_current PROPERTIES LABELS cli)
