# heavelab_ui: the Qt 6 Widgets + Qt Charts desktop layer over heavelab_model.
# Qt Charts headers are confined to plot_panel.cpp; the worker-side files use Qt Core only.
add_library(heavelab_ui STATIC
  sim_types.h
  edit_mailbox.h edit_mailbox.cpp
  csv_spool.h csv_spool.cpp
  event_detectors.h event_detectors.cpp
  kpi_window.h kpi_window.cpp
  sim_worker.h sim_worker.cpp
  sim_controller.h sim_controller.cpp
  history_buffer.h history_buffer.cpp
  decimator.h decimator.cpp
  axis_scaler.h axis_scaler.cpp
  plot_panel.h plot_panel.cpp
  display_units.h display_units.cpp
  param_control.h param_control.cpp
  parameter_panel.h parameter_panel.cpp
  kpi_panel.h kpi_panel.cpp
  chart_export.h chart_export.cpp
  main_window.h main_window.cpp
  headless_run.h headless_run.cpp
)
set_target_properties(heavelab_ui PROPERTIES AUTOMOC ON)
target_include_directories(heavelab_ui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(heavelab_ui
  PUBLIC heavelab_model Qt6::Core Qt6::Gui Qt6::Widgets Qt6::Charts
  PRIVATE Qt6::Svg)
heavelab_warnings(heavelab_ui)
