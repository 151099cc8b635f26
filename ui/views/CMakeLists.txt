# heavelab_views: the Qt Widgets half of the desktop app (windows, panels, exports). Qt Charts
# is used only inside charts/ (ChartWidget), since it is deprecated upstream.
add_library(heavelab_views STATIC
  trace_catalog.h trace_catalog.cpp
  axis_scaler.h axis_scaler.cpp
  decimator.h decimator.cpp
  charts/chart_overlays.h charts/chart_overlays.cpp
  charts/chart_widget.h charts/chart_widget.cpp
  charts/bode_chart.h charts/bode_chart.cpp
  plot_panel.h plot_panel.cpp
  bode_panel.h bode_panel.cpp
  display_units.h display_units.cpp
  wheel_guard.h wheel_guard.cpp
  param_control.h param_control.cpp
  parameter_panel.h parameter_panel.cpp
  kpi_panel.h kpi_panel.cpp
  chart_export.h chart_export.cpp
  main_window.h main_window.cpp
  main_window_instructor.cpp
  event_log_panel.h event_log_panel.cpp
  instructor_panel.h instructor_panel.cpp
  headless_run.h headless_run.cpp
  console/bar_gauge.h console/bar_gauge.cpp
  console/alarm_lamp.h console/alarm_lamp.cpp
  console/score_panel.h console/score_panel.cpp
  console/console_panel.h console/console_panel.cpp
  console/debrief.h console/debrief.cpp
  main_window_training.cpp
)
set_target_properties(heavelab_views PROPERTIES AUTOMOC ON)
target_link_libraries(heavelab_views
  PUBLIC heavelab_session Qt6::Gui Qt6::Widgets
  PRIVATE Qt6::Charts Qt6::Svg)
heavelab_warnings(heavelab_views)
# the name the app and the UI tests link
add_library(heavelab_ui INTERFACE)
target_link_libraries(heavelab_ui INTERFACE heavelab_views heavelab_session)
