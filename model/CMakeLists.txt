# heavelab_model: the Qt-free model library (Eigen, SUNDIALS CVODE, nlohmann-json only).
add_library(heavelab_model STATIC
  physics/params.cpp
  physics/model_setup.cpp
  physics/feedforward.cpp
  physics/heave.cpp
  physics/numeric_csv.cpp
  physics/vessel_rao.cpp
  physics/heave_record.cpp
  physics/dynamics.cpp
  solver/cvode_integrator.cpp
  solver/serial_vector_ops.cpp
  solver/newton_solver.cpp
  run/simulation.cpp
  run/continued_edit.cpp
  run/events.cpp
  training/faults.cpp
  training/wob_setpoint.cpp
  training/rig_instruments.cpp
  training/scoring.cpp
  training/console_actions.cpp
  analysis/metrics.cpp
  analysis/metric_text.cpp
  analysis/plausibility.cpp
  analysis/modal.cpp
  analysis/linear_model.cpp
  analysis/frequency_response.cpp
  analysis/psd.cpp
  analysis/peak_statistics.cpp
  io/scenario.cpp
  io/scenario_json.cpp
  io/scenario_values.cpp
  io/scenario_events.cpp
  io/scenario_scoring.cpp
  io/scenario_file.cpp
  io/scenario_library.cpp
  io/csv_writer.cpp
  physics/signal_table.cpp
  run/lanes.cpp
  util/text_limits.cpp
  util/output_file.cpp
  study/text_parse.cpp
  study/axis.cpp
  study/shard.cpp
  study/case_run.cpp
  study/runner.cpp
  study/sweep.cpp
  study/scatter_diagram.cpp
  study/operability.cpp
  study/operable_fraction.cpp
  study/study_file.cpp
)
target_include_directories(heavelab_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# CVODE linked statically where the static libraries exist (speed): its calls into the
# vector and matrix operations become direct calls instead of PLT ones, and start-up loads one
# shared library less. Falls back to the shared libraries. SUNDIALS' dense linear solver is
# not used (cvode_integrator has its own), and Debian's static sunlinsoldense would pull in the
# shared dense matrix library, which a fully static CLI cannot link.
set(HEAVELAB_SUNDIALS SUNDIALS::cvode SUNDIALS::nvecserial SUNDIALS::sunmatrixdense)
if(TARGET SUNDIALS::cvode_static AND TARGET SUNDIALS::nvecserial_static AND
   TARGET SUNDIALS::sunmatrixdense_static)
  set(HEAVELAB_SUNDIALS SUNDIALS::cvode_static SUNDIALS::nvecserial_static
      SUNDIALS::sunmatrixdense_static)
endif()
# PUBLIC: code that calls SUNDIALS itself (tests/model/test_solver_kernels.cpp) gets the headers
# of the library that is linked, not whichever /usr/include has
target_link_libraries(heavelab_model
  PUBLIC Eigen3::Eigen ${HEAVELAB_SUNDIALS}
  PRIVATE nlohmann_json::nlohmann_json heavelab_preset_data)
heavelab_warnings(heavelab_model)
