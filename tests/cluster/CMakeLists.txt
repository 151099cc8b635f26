# A study on a real single-node Slurm cluster (ctest label "cluster"): see the script's header.
# Skipped (exit 77) where munge and Slurm are not installed; tools/install-deps.sh --test
# installs them.
add_test(NAME slurm_study_array_merge_equals_unsharded
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_study_test.sh $<TARGET_FILE:heavelab-cli>
                 ${PROJECT_SOURCE_DIR}/docs/slurm-study.sh)
set_tests_properties(slurm_study_array_merge_equals_unsharded PROPERTIES LABELS cluster
                     TIMEOUT 300 SKIP_RETURN_CODE 77)
