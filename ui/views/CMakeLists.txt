# heavelab_views: the Qt Widgets half of the desktop app (windows, panels, exports). Qt Charts
# is used only inside charts/ (the chart adapters), since it is deprecated upstream.
add_library(heavelab_views STATIC
  trace_catalog.h trace_catalog.cpp
  axis_scaler.h axis_scaler.cpp
  decimator.h decimator.cpp
  charts/chart_overlays.h charts/chart_overlays.cpp
  charts/axis_ticks.h charts/axis_ticks.cpp
  charts/chart_axes.h charts/chart_axes.cpp
  charts/chart_view.h charts/chart_view.cpp
  charts/chart_widget.h charts/chart_widget.cpp
  charts/bode_chart.h charts/bode_chart.cpp
  charts/chart_render.h charts/chart_render.cpp
  plot/time_view.h plot/time_view.cpp
  plot/refresh_pacer.h plot/refresh_pacer.cpp
  plot/plot_chart.h plot/plot_chart.cpp
  plot/y_axes.h plot/y_axes.cpp
  plot/chart_refresh.h plot/chart_refresh.cpp
  plot/plot_markers.h plot/plot_markers.cpp
  plot/cursor_readout.h plot/cursor_readout.cpp
  plot/traces_menu.h plot/traces_menu.cpp
  plot/layout_settings.h plot/layout_settings.cpp
  plot_panel.h plot_panel.cpp
  bode_panel.h bode_panel.cpp
  spectrum_panel.h spectrum_panel.cpp
  unit_system.h unit_system.cpp
  unit_choice.h unit_choice.cpp
  display_units.h display_units.cpp
  wheel_guard.h wheel_guard.cpp
  message_label.h message_label.cpp
  param_control.h param_control.cpp
  parameter_panel.h parameter_panel.cpp
  kpi_catalog.h kpi_catalog.cpp
  kpi_panel.h kpi_panel.cpp
  chart_export.h chart_export.cpp
  main_window.h main_window.cpp
  main_window_actions.cpp
  main_window_reports.cpp
  window/build_version.h window/build_version.cpp
  window/run_tool_bar.h window/run_tool_bar.cpp
  window/status_line.h window/status_line.cpp
  window/file_menu.h window/file_menu.cpp
  window/lanes_menu.h window/lanes_menu.cpp
  window/instructor_station.h window/instructor_station.cpp
  window/training_station.h window/training_station.cpp
  window/session_dialogs.h window/session_dialogs.cpp
  window/screen_fit.h window/screen_fit.cpp
  event_log_panel.h event_log_panel.cpp
  instructor_panel.h instructor_panel.cpp
  headless_run.h headless_run.cpp
  console/bar_gauge.h console/bar_gauge.cpp
  console/alarm_lamp.h console/alarm_lamp.cpp
  console/score_panel.h console/score_panel.cpp
  console/score_rows.h console/score_rows.cpp
  console/console_panel.h console/console_panel.cpp
  console/debrief.h console/debrief.cpp
  console/debrief_bounds.h console/debrief_bounds.cpp
  report/report_document.h report/report_document.cpp
  report/table_widths.h report/table_widths.cpp
  report/report_charts.h report/report_charts.cpp
  report/run_report.h report/run_report.cpp
  report/report_sections.h report/report_sections.cpp
  report/report_export.h report/report_export.cpp
  report/report_dialog.h report/report_dialog.cpp
  study/study_job.h study/study_job.cpp
  study/heat_map.h study/heat_map.cpp
  study/sweep_form.h study/sweep_form.cpp
  study/sweep_plot.h study/sweep_plot.cpp
  study/sweep_view.h study/sweep_view.cpp
  study/operability_view.h study/operability_view.cpp
  study/operability_tables.cpp
  study/operability_cells.h study/operability_cells.cpp
  study/study_tabs.h study/study_tabs.cpp
)
# Qt Charts stays behind the adapter folder: configuring fails when another source includes it.
get_target_property(_views_sources heavelab_views SOURCES)
foreach(_src IN LISTS _views_sources)
  if(NOT _src MATCHES "^charts/")
    file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${_src} _charts_includes
         REGEX "#include[ \t]*<(QtCharts/|Q[A-Za-z]*(Chart|Series|Axis)[A-Za-z]*>)")
    if(_charts_includes)
      message(FATAL_ERROR "ui/views/${_src} includes Qt Charts, which only ui/views/charts/ may: ${_charts_includes}")
    endif()
  endif()
endforeach()
set_target_properties(heavelab_views PROPERTIES AUTOMOC ON)
target_link_libraries(heavelab_views
  PUBLIC heavelab_session Qt6::Gui Qt6::Widgets
  PRIVATE Qt6::Charts Qt6::Svg)
heavelab_warnings(heavelab_views)
# version and git revision (window/build_version.h; cmake/build_info.cmake, refreshed at every build)
set(_build_info_dir ${CMAKE_CURRENT_BINARY_DIR}/generated)
add_custom_target(heavelab_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${_build_info_dir}/heavelab_build_info.h
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${_build_info_dir}/heavelab_build_info.h
  COMMENT "HeaveLab build info (git revision)" VERBATIM)
add_dependencies(heavelab_views heavelab_build_info)
target_include_directories(heavelab_views PRIVATE ${_build_info_dir})
# the name the app and the UI tests link
add_library(heavelab_ui INTERFACE)
target_link_libraries(heavelab_ui INTERFACE heavelab_views heavelab_session)
