# heavelab_session: the Qt Core half of the desktop app — the worker thread and the pieces it
# drives (lanes, run clock, edits, sample fan-out, console, snapshots, background jobs),
# controller, edit mailbox, run record and store, KPI windows, event detectors, run recipe (CSV
# export), scenario document. No Widgets, no Charts: everything here is testable without a display.
add_library(heavelab_session STATIC
  session_types.h
  messages.h messages.cpp
  edit_mailbox.h edit_mailbox.cpp
  event_detectors.h event_detectors.cpp
  kpi_window.h kpi_window.cpp
  run_record.h run_record.cpp
  record_directory.h record_directory.cpp
  run_store.h run_store.cpp
  run_recipe.h run_recipe.cpp
  scenario_document.h scenario_document.cpp
  run_clock.h run_clock.cpp
  lane_set.h lane_set.cpp
  edit_applier.h edit_applier.cpp
  sample_fanout.h sample_fanout.cpp
  console_session.h console_session.cpp
  snapshot_store.h snapshot_store.cpp
  exercise_timeline.h exercise_timeline.cpp
  background_jobs.h background_jobs.cpp
  sim_worker.h sim_worker.cpp sim_worker_exercise.cpp
  sim_controller.h sim_controller.cpp
  console_types.h
  alarm_latch.h alarm_latch.cpp
  session_file.h session_file.cpp
  session_compare.h session_compare.cpp
  console_feed.h console_feed.cpp
  session_replay.h session_replay.cpp
  session_rerun.h session_rerun.cpp
  scenario_session.h scenario_session.cpp
  report_kpi_job.h report_kpi_job.cpp
)
set_target_properties(heavelab_session PROPERTIES AUTOMOC ON)
target_include_directories(heavelab_session PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(heavelab_session PUBLIC heavelab_model Qt6::Core PRIVATE nlohmann_json::nlohmann_json)
heavelab_warnings(heavelab_session)
