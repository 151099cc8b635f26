# Benchmarks (Google Benchmark); not part of ctest: run build/tests/bench/heavelab_model_bench.
find_package(benchmark REQUIRED)
add_executable(heavelab_model_bench model_bench.cpp)
target_link_libraries(heavelab_model_bench PRIVATE heavelab_model benchmark::benchmark)
heavelab_warnings(heavelab_model_bench)
# the whole-process benchmark execs the CLI of this build tree (HEAVELAB_CLI overrides it)
target_compile_definitions(heavelab_model_bench PRIVATE HEAVELAB_CLI_PATH="$<TARGET_FILE:heavelab-cli>")
add_dependencies(heavelab_model_bench heavelab-cli)

# the study runner's scaling, 8 A3 cases with 1 and 2 jobs.
add_executable(heavelab_study_bench study_bench.cpp)
target_link_libraries(heavelab_study_bench PRIVATE heavelab_model benchmark::benchmark)
heavelab_warnings(heavelab_study_bench)
