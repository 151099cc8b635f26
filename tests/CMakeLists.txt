# ctest entry point. Labels: unit (model), behaviour (the presets' expected behaviours and
# convergence), cli, ui, slow, cluster (a real Slurm cluster), package (the install tree and
# the .deb). Benchmarks and performance probes are not tests
# (HEAVELAB_BUILD_BENCHMARKS).
find_package(GTest REQUIRED)
add_subdirectory(model)
add_subdirectory(cli)
add_subdirectory(fuzz)
add_subdirectory(cluster)
if(HEAVELAB_BUILD_GUI)
  add_subdirectory(package)
endif()
if(HEAVELAB_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(HEAVELAB_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
