# UI tests (QtTest, ctest label "ui"), run headless with QT_QPA_PLATFORM=offscreen, plus the
# UI benchmarks (Google Benchmark) and a manual performance probe (HEAVELAB_BUILD_BENCHMARKS,
# not part of ctest).
find_package(Qt6 6.4 REQUIRED COMPONENTS Test Svg)

set(_ui_test_env
  "QT_QPA_PLATFORM=offscreen"
  "XDG_RUNTIME_DIR=${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime"
  "XDG_CONFIG_HOME=${CMAKE_CURRENT_BINARY_DIR}/xdg-config")
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/xdg-runtime ${CMAKE_CURRENT_BINARY_DIR}/xdg-config)

function(heavelab_ui_test name timeout)
  add_executable(${name} ${name}.cpp ui_test_util.h)
  target_link_libraries(${name} PRIVATE heavelab_ui Qt6::Test Qt6::Svg)
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_compile_definitions(${name} PRIVATE HEAVELAB_CLI_PATH="$<TARGET_FILE:heavelab-cli>")
  heavelab_warnings(${name})
  # the Qt headers compiled once, by the first UI test, for all of them
  if(_ui_pch_owner)
    heavelab_reuse_precompiled_headers(${name} ${_ui_pch_owner})
  else()
    heavelab_precompile_headers(${name} qt_test)
    set(_ui_pch_owner ${name} PARENT_SCOPE)
  endif()
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS ui TIMEOUT ${timeout}
                       ENVIRONMENT "${_ui_test_env}")
endfunction()

# pure logic of the UI layer: decimation, axis scaling, buffers, detectors, KPI window, spool
heavelab_ui_test(ui_logic_test 60)
# the charts' time view (follow, pan, zoom, drag against hand-computed ranges) and refresh pacing
heavelab_ui_test(ui_time_view_test 30)
# the worker's pieces without a thread: run clock, edit plan, snapshot store, console state
heavelab_ui_test(ui_session_pieces_test 60)
add_dependencies(ui_logic_test heavelab-cli)  # its recipe CSV is compared with the real CLI's
# the window end to end: edits, run control, exports, CSV = heavelab-cli, KPIs, errors, shutdown
heavelab_ui_test(ui_window_test 120)
add_dependencies(ui_window_test heavelab-cli)  # the CSV test also compares with the real CLI
# charts that hold up: resize = fresh, wheel without focus, KPI reset, record, identity
heavelab_ui_test(ui_layout_test 120)
# lanes on the same sea: exact single-run metrics, CSV with a lane column, aligned restarts
heavelab_ui_test(ui_lanes_test 180)
add_dependencies(ui_lanes_test heavelab-cli)
# the driller's console = the model's instruments, live score = CLI score, session
# record/replay bit for bit, damaged session files refused, the console at 1024x700, an exercise
# ends at its t_end
heavelab_ui_test(ui_console_test 180)
add_dependencies(ui_console_test heavelab-cli heavelab)  # heavelab: an exercise's --run-for --quit
target_link_libraries(ui_console_test PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(ui_console_test PRIVATE HEAVELAB_GUI_PATH="$<TARGET_FILE:heavelab>")
# a replayed session reads as the live run: the score table's rows, backtracks listed, the
# re-run of a session with snapshots and backtracks bit for bit
heavelab_ui_test(ui_replay_test 180)
target_link_libraries(ui_replay_test PRIVATE nlohmann_json::nlohmann_json)
# the instructor station: events live at exact times, trigger now, timeline, backtrack
heavelab_ui_test(ui_instructor_test 180)
add_dependencies(ui_instructor_test heavelab-cli)
# responsiveness while the model runs as fast as possible
heavelab_ui_test(ui_latency_test 60)
# a latency probe: alone on the machine, not beside another test's model at full speed
set_tests_properties(ui_latency_test PROPERTIES RUN_SERIAL TRUE)
heavelab_ui_test(gui_kill_test 90)  # SIGTERM/SIGINT/terminate() at random moments; exit within 2 s
set_tests_properties(gui_kill_test PROPERTIES RUN_SERIAL TRUE)  # its full-speed GUIs skew timings

if(HEAVELAB_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  # one refresh of the four charts (decimate + replace, and with the repaint)
  add_executable(heavelab_ui_bench ui_bench.cpp)
  target_link_libraries(heavelab_ui_bench PRIVATE heavelab_ui benchmark::benchmark)
  heavelab_warnings(heavelab_ui_bench)
  # the live pipeline without drawing vs the headless model (real-time factors)
  add_executable(heavelab_session_bench session_bench.cpp)
  target_link_libraries(heavelab_session_bench PRIVATE heavelab_session benchmark::benchmark)
  heavelab_warnings(heavelab_session_bench)
  # manual probe: CPU at 1x, UI latency at full speed, RSS over a long 10x run (see --help)
  add_executable(heavelab_ui_perf ui_perf.cpp)
  target_link_libraries(heavelab_ui_perf PRIVATE heavelab_ui)
  heavelab_warnings(heavelab_ui_perf)
endif()
# the one-click report: KPIs = heavelab-cli run/compare, vector charts, pages, atomic writes
heavelab_ui_test(ui_report_test 240)
add_dependencies(ui_report_test heavelab-cli heavelab)
target_compile_definitions(ui_report_test PRIVATE HEAVELAB_GUI_PATH="$<TARGET_FILE:heavelab>")
# sweep and operability tabs: CSV = heavelab-cli sweep, cancel, tables = heavelab-cli operability
heavelab_ui_test(ui_study_test 300)
add_dependencies(ui_study_test heavelab-cli)
