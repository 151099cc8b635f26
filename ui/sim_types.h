// Value types that cross the UI/worker thread boundary. They are copied through queued
// connections; none holds a pointer or shares mutable state, so no locking is needed.
//
//   worker -> UI : SimBatch (samples + markers), RunStatus, KpiResult, ParamsReport
//   UI -> worker : heavelab::Params (whole scenario), ParamEdit values via EditMailbox
//
// Units are SI as in the model (N, m, s); the UI converts to kN / mm only for display.
#pragma once

#include <QMetaType>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <limits>
#include <vector>

#include "model/metrics.h"
#include "model/params.h"
#include "model/signals.h"
#include "model/simulation.h"

namespace heavelab::ui {

// Speed factor meaning "as fast as possible" (wall-clock bounded chunks, no pacing).
inline constexpr double kAsFastAsPossible = std::numeric_limits<double>::infinity();
// "No stop time".
inline constexpr double kNoStopTime = std::numeric_limits<double>::infinity();

// One output sample reduced to what the charts show.
struct PlotSample {
    double t = 0;         // s
    double heave = 0;     // x1, m
    double comp = 0;      // x7, m
    double block = 0;     // x9, m
    double bit = 0;       // x_b, m
    double stroke = 0;    // x7 - x1, m
    double actForce = 0;  // F_act, N
    double bitLoad = 0;   // F_c, N
    double ropeLoad = 0;  // T2, N
};

inline PlotSample toPlotSample(const Sample& s) {
    return {s.t, s.s.heave, s.s.comp, s.s.block, s.s.bitPos, s.s.stroke, s.s.actForce,
            s.s.bitLoad, s.s.ropeLoad};
}

enum class MarkerKind { kStrokeReversal, kLiftOff };

// An event drawn on the charts: a stroke reversal at (t, stroke) or a lift-off at (t, 0).
struct Marker {
    double t = 0;
    double value = 0;
    MarkerKind kind = MarkerKind::kStrokeReversal;
};

// Samples produced by one or more worker ticks. runId changes whenever the run restarts at
// t = 0 (reset, scenario load, re-balancing edit): the UI then drops its history first.
struct SimBatch {
    std::uint64_t runId = 0;
    std::vector<PlotSample> samples;
    std::vector<Marker> markers;
};

enum class RunState { kPaused, kRunning, kFailed };

struct RunStatus {
    RunState state = RunState::kPaused;
    std::uint64_t runId = 0;
    double simTime = 0;          // time of the last sample, s
    double realTimeFactor = 0;   // simulated s per wall s, measured over ~0.5 s
    double speed = 1.0;          // requested factor (kAsFastAsPossible = max)
    double stopTime = kNoStopTime;
    long samples = 0;            // samples in this run
    bool spoolFull = false;      // CSV spool reached its size cap (export is truncated)
    unsigned warnings = 0;       // spec 13.3 PlausibilityFlag bits seen since the last status
    SolverStats stats;
};

// Live KPIs: computeMetrics() over the last N heave periods, samples [k0, k1) of run runId.
struct KpiResult {
    std::uint64_t runId = 0;
    long k0 = 0;
    long k1 = 0;
    double t0 = 0;           // time of sample k0, s
    double t1 = 0;           // time of sample k1 - 1, s
    double periods = 0;      // N requested
    double period = 0;       // heave period used, s (heave_T, or Tp for JONSWAP)
    bool partial = false;    // fewer samples than N periods available yet
    MetricList metrics;      // spec 12.3 names and order; empty if no samples
};

// Answer of the worker to a parameter edit or a scenario load.
struct ParamsReport {
    EditEffect effect = EditEffect::kNone;
    QStringList keys;        // edited keys ("*" for a whole scenario)
    Params params;           // the parameters the model now runs with (authoritative)
    QString message;         // why an edit was refused (empty if accepted)
};

}  // namespace heavelab::ui

Q_DECLARE_METATYPE(heavelab::ui::SimBatch)
Q_DECLARE_METATYPE(heavelab::ui::RunStatus)
Q_DECLARE_METATYPE(heavelab::ui::KpiResult)
Q_DECLARE_METATYPE(heavelab::ui::ParamsReport)
Q_DECLARE_METATYPE(heavelab::Params)
