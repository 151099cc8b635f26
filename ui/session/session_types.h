// Value types that cross the UI/worker thread boundary. They are copied through queued
// connections; none holds a pointer or shares mutable state, so no locking is needed.
//
//   worker -> UI : SimBatch (record extent + markers), RunStatus, KpiResult, ParamsReport
//   UI -> worker : heavelab::Params (whole scenario), edits via EditMailbox
//
// Units are SI as in the model (N, m, s); the views convert for display.
#pragma once

#include <QMetaType>
#include <QString>
#include <QStringList>

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "model/analysis/metrics.h"
#include "model/physics/params.h"
#include "model/physics/signal_table.h"
#include "model/run/simulation.h"

namespace heavelab::ui {

// Comparison lanes: A (the scenario) and up to two more configurations on the same sea.
inline constexpr int kMaxLanes = 3;
inline QString laneName(int lane) { return QString(QChar(u'A' + lane)); }

// Speed factor meaning "as fast as possible" (wall-clock bounded chunks, no pacing).
inline constexpr double kAsFastAsPossible = std::numeric_limits<double>::infinity();
// "No stop time".
inline constexpr double kNoStopTime = std::numeric_limits<double>::infinity();

// Chart markers: a stroke reversal at (t, stroke), a lift-off at (t, 0), an applied live edit,
// or an exercise event (a scheduled event of the scenario, or a fault triggered now).
enum class MarkerKind { kStrokeReversal, kLiftOff, kEdit, kEvent };

struct Marker {
    double t = 0;
    double value = 0;  // SI value of the marked signal (stroke in m, bit load in N)
    MarkerKind kind = MarkerKind::kStrokeReversal;
    QString label;     // edits: what changed; events: the event's label (or its keys)
    QString keys;      // edits and events: "key=value, ..." as applied (the event log's column)
};

// A snapshot the worker holds (the model's full state of every lane at time t).
struct SnapshotInfo {
    int id = 0;
    QString name;
    double t = 0;
};

using SignalRow = std::array<float, kSignalCount>;

// What the worker has added to the run record since the last batch. runId changes whenever
// the run restarts at t = 0 (reset, scenario load, re-balancing edit): the UI then drops its
// view of the old run first.
struct SimBatch {
    std::uint64_t runId = 0;
    int lane = 0;
    double dt = 0.005;          // s between rows (dt_out of the run)
    long firstRow = 0;          // oldest row still in the record
    long rows = 0;              // rows [firstRow, rows) are readable
    SignalRow staticRow{};      // row 0 (the balanced equilibrium): "motion about static"
    std::vector<Marker> markers;
};

enum class RunState { kPaused, kRunning, kFailed };

struct RunStatus {
    RunState state = RunState::kPaused;
    int lanes = 1;               // lanes running in lockstep
    std::uint64_t runId = 0;
    double simTime = 0;          // time of the last sample, s
    double realTimeFactor = 0;   // simulated s per wall s (last measured)
    double speed = 1.0;          // requested factor (kAsFastAsPossible = max)
    double stopTime = kNoStopTime;     // s: where the run pauses (the stop time or the exercise end)
    double exerciseEnd = kNoStopTime;  // s: the exercise's t_end, beyond which it does not run
    long samples = 0;            // samples in this run
    std::int64_t recordBytes = 0;  // size of the run record on disk
    bool recordTrimmed = false;  // the oldest history was dropped (record cap)
    QString recordError;         // the record could not be written (charts stop; CSV still works)
    unsigned warnings = 0;       // PlausibilityFlag bits seen since the last status
    SolverStats stats;
};

// Which samples the live KPIs cover.
enum class KpiMode {
    kLastPeriods,    // the latest N heave periods (N * heave_T, or N * Tp for JONSWAP)
    kScenarioWindow  // [t_win0, t_end) of the scenario: exactly what heavelab-cli run reports
};

struct KpiResult {
    std::uint64_t runId = 0;
    int lane = 0;
    KpiMode mode = KpiMode::kLastPeriods;
    long k0 = 0;
    long k1 = 0;
    double t0 = 0;           // time of sample k0, s
    double t1 = 0;           // time of sample k1 - 1, s
    double periods = 0;      // N requested (kLastPeriods)
    double period = 0;       // heave period used, s
    double windowStart = 0;  // kScenarioWindow: t_win0 and t_end, s
    double windowEnd = 0;
    bool partial = false;    // the window is not full yet
    QString unavailable;     // why there are no metrics (empty window, too long a window)
    MetricList metrics;      // metric names and order; empty if unavailable
};

// Answer of the worker to a parameter edit or a scenario load.
struct ParamsReport {
    int lane = 0;            // -1: the lane set changed (every lane's parameters follow)
    EditEffect effect = EditEffect::kNone;
    QStringList keys;        // edited keys ("*" for a whole scenario)
    Params params;           // the parameters the model now runs with (authoritative)
    QString message;         // why an edit was refused (empty if accepted)
    double t = 0;            // simulated time at which it took effect
    // The start parameters plus the live edits, without the exercise's events: what a saved
    // scenario starts from (ScenarioDocument), and what Reset restarts with.
    Params base;
};

}  // namespace heavelab::ui

Q_DECLARE_METATYPE(heavelab::ui::SimBatch)
Q_DECLARE_METATYPE(heavelab::ui::RunStatus)
Q_DECLARE_METATYPE(heavelab::ui::KpiResult)
Q_DECLARE_METATYPE(heavelab::ui::ParamsReport)
Q_DECLARE_METATYPE(heavelab::Params)
Q_DECLARE_METATYPE(heavelab::ui::SnapshotInfo)
