# Fuzz targets for the scenario reader and the --set parser. With HEAVELAB_FUZZ=ON (clang):
# libFuzzer executables fuzz_scenario and fuzz_set (-fsanitize=fuzzer; the rest is instrumented
# by the top-level CMakeLists); tools/sanitizers.sh runs them briefly. Otherwise (any compiler):
# the same targets linked to replay_main.cpp, and ctest replays the checked-in corpus through
# them (label unit).
set(_seed_scenario ${PROJECT_SOURCE_DIR}/resources/scenarios ${CMAKE_CURRENT_SOURCE_DIR}/corpus/scenario)
set(_seed_set ${CMAKE_CURRENT_SOURCE_DIR}/corpus/set)

foreach(_t scenario set)
  if(HEAVELAB_FUZZ)
    set(_exe fuzz_${_t})
    add_executable(${_exe} fuzz_${_t}.cpp)
    target_link_options(${_exe} PRIVATE -fsanitize=fuzzer)
  else()
    set(_exe fuzz_replay_${_t})
    add_executable(${_exe} fuzz_${_t}.cpp replay_main.cpp)
  endif()
  target_link_libraries(${_exe} PRIVATE heavelab_model)
  heavelab_warnings(${_exe})
endforeach()

if(NOT HEAVELAB_FUZZ AND HEAVELAB_BUILD_TESTS)
  add_test(NAME fuzz_corpus_scenario COMMAND fuzz_replay_scenario ${_seed_scenario})
  add_test(NAME fuzz_corpus_set COMMAND fuzz_replay_set ${_seed_set})
  set_tests_properties(fuzz_corpus_scenario fuzz_corpus_set PROPERTIES LABELS unit TIMEOUT 300)
endif()
