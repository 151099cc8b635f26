# Entry points. heavelab-cli links the model only (no Qt); heavelab is the desktop application.
# The subcommands live in a small library (their engine is the model's study/ folder).
add_library(heavelab_cli_core STATIC
  cli/cli_common.cpp
  cli/catalog_commands.cpp
  cli/cell_table.cpp
  cli/compare_command.cpp
  cli/freq_command.cpp
  cli/info_commands.cpp
  cli/markdown_table.cpp
  cli/merge_command.cpp
  cli/merge_shard.cpp
  cli/operability_command.cpp
  cli/operability_output.cpp
  cli/progress.cpp
  cli/run_command.cpp
  cli/shard_options.cpp
  cli/spectra_output.cpp
  cli/sweep_command.cpp
  cli/text_table.cpp
)
target_include_directories(heavelab_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heavelab_cli_core PUBLIC heavelab_model CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
heavelab_warnings(heavelab_cli_core)
# CLI11 (Debian's, header-only) costs ~7 s of compiling in every file that includes it, more
# than most of the CLI's files themselves, and every file instantiates the same CLI11 and
# ordered_json templates again: the CLI's files are compiled in three unity groups instead
# (measured: a third of the CPU time). Names in the anonymous namespaces of one group must be
# distinct, or overloads of distinct types (merge_command and merge_shard both have a refuse());
# a file in no group compiles alone.
option(HEAVELAB_CLI_UNITY "Compile the CLI's files in three unity groups (faster full builds)" ON)
if(HEAVELAB_CLI_UNITY)
  set_target_properties(heavelab_cli_core PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set(_heavelab_cli_groups
    "cli_common catalog_commands cell_table compare_command freq_command info_commands"
    "markdown_table merge_command operability_command operability_output progress text_table"
    "merge_shard run_command shard_options spectra_output sweep_command")
  set(_g 0)
  foreach(_files IN LISTS _heavelab_cli_groups)
    separate_arguments(_files)
    list(TRANSFORM _files PREPEND cli/)
    list(TRANSFORM _files APPEND .cpp)
    set_source_files_properties(${_files} PROPERTIES UNITY_GROUP cli_${_g})
    math(EXPR _g "${_g} + 1")
  endforeach()
endif()
add_executable(heavelab-cli cli_main.cpp)
target_compile_definitions(heavelab-cli PRIVATE HEAVELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(heavelab-cli PRIVATE heavelab_cli_core heavelab_model CLI11::CLI11 nlohmann_json::nlohmann_json)
heavelab_warnings(heavelab-cli)
# docs/parameters.md and docs/signals-and-faults.md from the CLI's markdown (ctest
# cli_docs_tables_current checks that the committed files are current)
add_custom_target(docs_tables
  COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:heavelab-cli> -DDOCS=${PROJECT_SOURCE_DIR}/docs
          -DMODE=write -P ${PROJECT_SOURCE_DIR}/cmake/docs_tables.cmake
  DEPENDS heavelab-cli VERBATIM)
# start-up: scripts and cluster jobs start `run` many times. A fully static CLI has
# no dynamic loader work (symbol binding, mapping libc/libm: ~2 ms and ~60 page faults per
# process here); it uses no NSS, dlopen or named locales, which static glibc lacks. Where the
# static libraries are missing, libstdc++/libgcc alone are linked in. Not with the sanitizer
# runtimes.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT CMAKE_CXX_FLAGS MATCHES "sanitize")
  include(CheckCXXSourceCompiles)
  set(CMAKE_REQUIRED_LINK_OPTIONS -static)
  check_cxx_source_compiles("#include <cmath>\n#include <string>\nint main(int c, char**) { return static_cast<int>(std::pow(std::to_string(c).size(), 0.5)); }"
                            HEAVELAB_CAN_LINK_STATIC)
  unset(CMAKE_REQUIRED_LINK_OPTIONS)
  if(HEAVELAB_CAN_LINK_STATIC)
    target_link_options(heavelab-cli PRIVATE -static)
  else()
    target_link_options(heavelab-cli PRIVATE -static-libstdc++ -static-libgcc)
  endif()
endif()

if(HEAVELAB_BUILD_GUI)
  # the window's icon, compiled in (nothing is read from the source tree at run time)
  qt_add_resources(_heavelab_icon ${PROJECT_SOURCE_DIR}/resources/desktop/heavelab.qrc)
  add_executable(heavelab gui_main.cpp ${_heavelab_icon})
  target_link_libraries(heavelab PRIVATE heavelab_ui)
  # the version both programs report: the project VERSION in the top-level CMakeLists.txt
  target_compile_definitions(heavelab PRIVATE HEAVELAB_VERSION="${PROJECT_VERSION}")
  heavelab_warnings(heavelab)
endif()
