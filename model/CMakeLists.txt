# heavelab_model: the Qt-free model library (Eigen, SUNDIALS CVODE, nlohmann-json only).
add_library(heavelab_model STATIC
  params.cpp
  model_setup.cpp
  feedforward.cpp
  heave.cpp
  dynamics.cpp
  cvode_integrator.cpp
  simulation.cpp
  events.cpp
  faults.cpp
  wob_setpoint.cpp
  rig_instruments.cpp
  scoring.cpp
  metrics.cpp
  metric_text.cpp
  plausibility.cpp
  modal.cpp
  linear_model.cpp
  frequency_response.cpp
  scenario.cpp
  csv_writer.cpp
  signal_table.cpp
  lanes.cpp
  text_limits.cpp
  output_file.cpp
  study/text_parse.cpp
  study/axis.cpp
  study/shard.cpp
  study/case_run.cpp
  study/runner.cpp
  study/sweep.cpp
  study/operability.cpp
  study/study_file.cpp
)
target_include_directories(heavelab_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(heavelab_model
  PUBLIC Eigen3::Eigen
  PRIVATE SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense
          nlohmann_json::nlohmann_json heavelab_preset_data)
heavelab_warnings(heavelab_model)
