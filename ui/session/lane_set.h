// LaneSet: the lanes of the session — one heavelab::Simulation each, A (the scenario) and up to
// two comparison lanes — with the bookkeeping the worker keeps per lane (record writer, run
// recipe, detectors, KPI windows, markers), advanced in lockstep.
//
// Every lane runs on lane A's sea (model/run/lanes.h: heave input and seed, t_end, metric window,
// dt_out are A's), and every lane advances to the same output time at every chunk, so the same
// sea reaches every configuration and the charts compare like with like.
//
// Each lane keeps two parameter sets: params (what the model runs with now, the exercise's
// events included) and base (start parameters + live edits, no events): Reset and re-balancing
// edits restart from base, and the event schedule applies again from t = 0.
//
// The live run is open-ended: the model runs with t_end = kOpenEndTime (the scenario's own t_end
// is kept in params for saving and the scenario KPI window); stop times are the worker's.
// Thread: the worker's; each lane's Simulation is created and destroyed there.
#pragma once

#include <QElapsedTimer>
#include <QString>
#include <QStringList>

#include <cstdint>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "model/run/events.h"
#include "model/run/simulation.h"
#include "ui/session/event_detectors.h"
#include "ui/session/kpi_window.h"
#include "ui/session/run_recipe.h"
#include "ui/session/session_types.h"

namespace heavelab::ui {

class RecordWriter;

inline constexpr double kOpenEndTime = 1e6;  // s: the model's t_end in the live run

struct Lane {
    int index = 0;
    Params params;  // user-facing (scenario t_end kept), the exercise's events included
    Params base;    // start + live edits, without events: what Reset restarts from
    std::unique_ptr<Simulation> sim;
    std::unique_ptr<SampleSink> sink;
    std::unique_ptr<RecordWriter> record;
    RunRecipe recipe;
    SimBatch pending;  // what the next batch to the UI carries
    StrokeReversalDetector reversals;
    LiftOffDetector liftOffs;
    KpiWindow kpi;
    ScenarioKpiWindow scenarioKpi;
    long samples = 0;
    // The run's markers (re-sent after a backtrack), the latest kMaxHistory of them: a run at
    // full speed for days marks a stroke reversal every half heave period, and the charts keep
    // no more than that either (RunStore::kMaxMarkers). historyDropped counts the oldest dropped.
    static constexpr std::size_t kMaxHistory = 200'000;
    std::vector<Marker> history;
    std::size_t historyDropped = 0;

    Lane();
    ~Lane();
    void mark(const Marker& m);  // into the next batch and the run's history
    void clearHistory();
    std::size_t markCount() const { return historyDropped + history.size(); }  // since the run began
    void truncateHistory(std::size_t count);  // back to the first `count` markers of the run
};

// What the lanes report while they advance (on the worker thread, inside advanceTo).
class LaneListener {
public:
    virtual void onSample(Lane& lane, const Sample& s) = 0;
    virtual void onScheduledEvent(Lane& lane, const ScenarioEvent& e, double t) = 0;

protected:
    ~LaneListener() = default;
};

struct LaneFailure {
    QString what;  // one line, "lane B: ..." with several lanes
    double t = 0;
};

// The parameters as the live model runs them: t_end = kOpenEndTime.
Params runParams(const Params& p);

class LaneSet {
public:
    LaneSet(QString recordDir, LaneListener& listener);
    ~LaneSet();
    // lane X records into recordDir/X
    static QString recordDirOf(const QString& recordDir, int lane);

    bool empty() const { return lanes_.empty(); }
    std::size_t size() const { return lanes_.size(); }
    int count() const { return static_cast<int>(lanes_.size()); }
    bool has(int lane) const { return lane >= 0 && lane < count(); }
    Lane& operator[](std::size_t i) { return *lanes_[i]; }
    const Lane& operator[](std::size_t i) const { return *lanes_[i]; }
    Lane& a() { return *lanes_.front(); }
    const Lane& a() const { return *lanes_.front(); }
    Simulation& simA() { return *lanes_.front()->sim; }
    const Simulation& simA() const { return *lanes_.front()->sim; }
    auto begin() { return lanes_.begin(); }
    auto end() { return lanes_.end(); }
    auto begin() const { return lanes_.begin(); }
    auto end() const { return lanes_.end(); }

    // A new lane with these parameters (on A's sea unless it is A) and the exercise's events.
    // Throws on bad parameters, leaving the set as it was.
    void add(const Params& params, const std::vector<ScenarioEvent>& events);
    void clear();  // removes the record files
    // Removes B or C: the remaining lanes keep their letters in order (C becomes B).
    void remove(int lane);

    // A lane's new parameters (on A's sea unless it is A), its model back to t = 0. For lane A,
    // events is the exercise: validated for every lane first, then every lane's schedule, and
    // A's sea reaches the other lanes. Throws before touching the run if anything is refused.
    void load(int lane, const Params& params, const std::vector<ScenarioEvent>* events);
    // Every model back to t = 0 with its lane's params (kept) / its base (params = base).
    void resetKeepingParams();
    void resetFromBase();
    // A fresh run runId of every lane at t = 0: empty record, detectors, KPI windows, markers;
    // the recipe starts from the lane's params with the events.
    void beginRun(std::uint64_t runId, const std::vector<ScenarioEvent>& events);
    void configureKpi(double periods);
    // A new timeline (validated) for every lane: events after now follow it, past ones stay.
    void reschedule(const std::vector<ScenarioEvent>& events);

    // Each lane's KPIs (lane index set) over the chosen window.
    std::vector<KpiResult> kpis(KpiMode mode, std::uint64_t runId) const;
    // The records' part of the status: bytes, trimmed, the first error.
    void recordStatus(RunStatus& st) const;

    // Every lane to output time t. On failure the first failing lane's message.
    std::optional<LaneFailure> advanceTo(double t);
    // Towards target (s) until the grid point at or below it, or the wall deadline.
    std::optional<LaneFailure> advanceUntil(double target, std::int64_t deadlineNs, const QElapsedTimer& wall);

private:
    std::unique_ptr<Lane> makeLane(int index, const Params& params, const std::vector<ScenarioEvent>& events);

    QString recordDir_;
    LaneListener& listener_;
    std::vector<std::unique_ptr<Lane>> lanes_;  // [0] = A
};

// ---- texts for the UI
// "active_on=0, F1=3000": the keys an event or edit set, for the event log
QString keyValues(const std::vector<std::pair<P, double>>& set);
QString eventLabel(const ScenarioEvent& e);  // its label, or its keys
QStringList keyNames(const std::vector<std::pair<P, double>>& set);
inline const QStringList kAllKeys{QStringLiteral("*")};
// A report of lane's parameters; base defaults to p.
ParamsReport paramsReport(int lane, EditEffect effect, QStringList keys, const Params& p, QString message,
                          double t, const Params* base = nullptr);

}  // namespace heavelab::ui
