# Entry points. heavelab-cli links the model only (no Qt); heavelab is the desktop application.
# The subcommands live in a small library (their engine is the model's study/ folder).
add_library(heavelab_cli_core STATIC
  cli/cli_common.cpp
  cli/cell_table.cpp
  cli/compare_command.cpp
  cli/freq_command.cpp
  cli/info_commands.cpp
  cli/merge_command.cpp
  cli/operability_command.cpp
  cli/progress.cpp
  cli/run_command.cpp
  cli/sweep_command.cpp
  cli/text_table.cpp
)
target_include_directories(heavelab_cli_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(heavelab_cli_core PUBLIC heavelab_model CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
heavelab_warnings(heavelab_cli_core)
add_executable(heavelab-cli cli_main.cpp)
target_compile_definitions(heavelab-cli PRIVATE HEAVELAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(heavelab-cli PRIVATE heavelab_cli_core heavelab_model CLI11::CLI11 nlohmann_json::nlohmann_json)
heavelab_warnings(heavelab-cli)

if(HEAVELAB_BUILD_GUI)
  add_executable(heavelab gui_main.cpp)
  target_link_libraries(heavelab PRIVATE heavelab_ui)
  heavelab_warnings(heavelab)
endif()
