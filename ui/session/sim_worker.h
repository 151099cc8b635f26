// SimWorker: drives the lanes of the session (lane_set.h: A, the scenario, and up to two
// comparison lanes on A's sea, in lockstep) on the worker thread. It keeps the timer, the tick
// and the entry points the controller calls; beside it:
//   lane_set        the lanes and their per-lane bookkeeping, advanced in lockstep
//   run_clock       pacing (speed, stop time) and the real-time factor
//   edit_applier    drained edits -> a plan -> applied (continued, or every lane restarted)
//   sample_fanout   each sample to record, detectors, KPI windows, console; batches to the UI
//   console_session lane A's driller's console and the session log
//   snapshot_store  snapshots (lanes + console + log in one struct) and backtrack
//   background_jobs CSV export and session save on a pool thread
//
// An edit that restarts one lane (re-balancing) restarts all of them at t = 0, and so does
// adding, removing or loading a lane: the lanes stay time-aligned on the same sea.
//
// THREADING (the invariants of this layer; see also sim_controller.h):
//  * A SimWorker is moved to a QThread by SimController. It EXCLUSIVELY owns the lanes: each
//    lane's heavelab::Simulation (and with it the SUNDIALS context and CVODE memory), run record
//    writer, run recipe, KPI windows and event detectors; and its tick QTimer. All are created
//    on the worker thread (initialize(), addLane()) and destroyed there (shutdown()).
//  * Every public member function below must run on the worker thread: the controller calls
//    them through QMetaObject::invokeMethod(worker, lambda, Qt::QueuedConnection).
//  * Driving: a worker QTimer (15 ms; 0 ms in "as fast as possible") advances the model by
//    speed * wall-dt, spending at most kTickBudgetNs of wall time per tick, then returns to the
//    event loop so queued commands (pause, reset, edits) are delivered between chunks.
//  * UI -> worker parameter edits: the shared EditMailbox (latest value per key), drained at
//    the start of every tick and on a queued drainEdits() nudge. The worker is the only writer
//    of the model's Params.
//  * Worker -> UI: value types only (session_types.h), as queued calls of the controller's
//    deliver...() (toUi below): record extents and markers (about every 25 ms), status (about
//    every 100 ms), KPIs (about every 0.5 s).
//    The samples themselves go to the run record files (run_record.h), not through signals.
//  * CSV export and session save: a copy of the run recipe is replayed on a QThreadPool thread
//    (its own Simulation); progress and the result come back as queued calls; cancel is an atomic.
//  * EXERCISE: the worker owns the event schedule (events_, lane A's scenario's events; every
//    lane gets the same schedule: faults are part of the exercise) and the snapshots. Scheduled
//    events and faults triggered now are markers of kind kEvent; live edits of kind kEdit (at the
//    sample time where the worker applied them).
//  * Snapshots: backtrack restores every lane and the console and starts a new run id whose
//    record is the old record's rows up to the snapshot (copied), so the charts and the CSV
//    export continue from there; later snapshots are discarded with the future they belonged
//    to. Any restart at t = 0 discards every snapshot.
#pragma once

#include <QElapsedTimer>
#include <QMetaObject>
#include <QObject>
#include <QString>

#include <algorithm>
#include <atomic>
#include <memory>
#include <vector>

#include "model/run/events.h"

#include "ui/session/console_session.h"
#include "ui/session/console_types.h"
#include "ui/session/edit_applier.h"
#include "ui/session/lane_set.h"
#include "ui/session/run_clock.h"
#include "ui/session/sample_fanout.h"
#include "ui/session/session_file.h"
#include "ui/session/session_types.h"
#include "ui/session/snapshot_store.h"

class QTimer;

namespace heavelab::ui {
class SimController;
}

namespace heavelab::ui {

class EditMailbox;

class SimWorker : public QObject, private LaneListener {
    Q_OBJECT
public:
    static constexpr qint64 kTickIntervalMs = RunClock::kTickIntervalMs;
    static constexpr qint64 kTickBudgetNs = RunClock::kTickBudgetNs;        // paced speeds: CPU cap per tick
    static constexpr qint64 kMaxTickBudgetNs = RunClock::kMaxTickBudgetNs;  // as fast as possible
    static constexpr double kStepSeconds = RunClock::kStepSeconds;          // "Step" advances this much
    // The live run is open-ended: the model runs with this t_end (the scenario's own t_end
    // is kept for saving and the scenario KPI window); stop times are handled here.
    static constexpr double kOpenEndTime = heavelab::ui::kOpenEndTime;

    // recordDir: the session's record directory; lane X records into recordDir/X.
    // ui: the controller that receives every report (on its own thread, queued).
    SimWorker(std::shared_ptr<EditMailbox> mailbox, QString recordDir, SimController* ui);
    static QString laneRecordDir(const QString& recordDir, int lane);
    ~SimWorker() override;

    void initialize(const heavelab::Params& params);
    void shutdown();

    // Replace a lane's parameters (preset / scenario file) and restart every lane at t = 0 (run
    // state kept). Lane A's sea applies to all lanes.
    void loadParams(int lane, const heavelab::Params& params);
    // The same, with the exercise's events (lane 0 only; they apply to every lane).
    void loadScenario(int lane, const heavelab::Params& params, std::vector<ScenarioEvent> events);
    // A new timeline while the run goes on: events after the current time follow it, events
    // already applied stay in the run (Reset replays the whole new timeline). Refused (with a
    // ParamsReport naming the event) if the schedule does not validate for a lane.
    void setEvents(std::vector<ScenarioEvent> events);
    // Applies e's keys now (at the last sample time) to every lane, as an event: marker kEvent,
    // not part of base (Reset undoes it). Refused like an edit if a key would re-balance.
    void triggerNow(const ScenarioEvent& e);
    void takeSnapshot(const QString& name);
    void backtrack(int snapshotId);
    // A new lane (at most kMaxLanes) with these parameters on A's sea; restarts every lane.
    void addLane(const heavelab::Params& params);
    void removeLane(int lane);  // B or C; restarts every lane
    void start();
    void pause();
    void step();
    void reset();                  // back to t = 0; a running run keeps running
    void setSpeed(double speed);   // factor, or kAsFastAsPossible
    void setStopTime(double t);    // pause when the run reaches t (kNoStopTime = never)
    void setKpiPeriods(double periods);
    void setKpiMode(KpiMode mode);
    void requestKpi();
    void drainEdits();
    // Replays the recipe into path on a pool thread; cancel is polled while it runs.
    // One lane: exactly heavelab-cli's CSV; several: a leading "lane" column (A, B, C).
    void exportCsv(const QString& path, std::shared_ptr<std::atomic<bool>> cancel);

    // ---- the driller's console, lane A
    // A trainee action becomes an event of the run at the next quiet output time
    // (Simulation::addEvent), so the run, its record and its score are exactly those of the same
    // scenario with the action written as an event (heavelab-cli run --score).
    void applyConsoleAction(const ConsoleAction& action);
    // Sets the scenario the console's scorer judges (its t_end and scoring section; the params
    // come from the run). Restarts the console feed.
    void setConsoleScenario(const Scenario& scenario);
    // Saves the current run of lane A as a session file (session_file.h): the header is taken
    // here, the record is recomputed from the recipe on a pool thread (float64, bit for bit the
    // live run). meta: id, title, description of the scenario; people: who ran it.
    void saveSession(const QString& path, const Scenario& meta, const SessionPeople& people);

private:
    // Worker -> UI: a queued call of the controller's deliver...() on the UI thread. The report
    // signals are declared once, on the SimController; the worker has none of its own.
    template <typename... Args, typename... Values>
    static void post(SimController* ui, void (SimController::*deliver)(Args...), Values&&... values) {
        QMetaObject::invokeMethod(
            ui, [c = ui, deliver, ... v = std::forward<Values>(values)] { (c->*deliver)(v...); },
            Qt::QueuedConnection);
    }
    template <typename... Args, typename... Values>
    void toUi(void (SimController::*deliver)(Args...), Values&&... values) const {
        post(ui_, deliver, std::forward<Values>(values)...);
    }

    // LaneListener: called by the lanes while they advance
    void onSample(Lane& lane, const Sample& s) override;
    void onScheduledEvent(Lane& lane, const ScenarioEvent& e, double t) override;

    void tick();
    bool ready() const { return !lanes_.empty(); }
    double simTime() const { return std::max(0.0, lanes_.simA().time()); }
    void restartAll();
    void lanesChanged();  // a lane added or removed: every lane restarts
    void reportAll();
    void report(const EditReport& r);
    // Advances towards target (s) until the grid point at or below it, or the deadline.
    // Returns false if the solver failed.
    bool advanceUntil(double target, qint64 deadlineNs);
    void fail(const QString& what, double t);
    void newRun();  // fresh runId, empty record/markers/KPI windows, t = 0 sample
    void updateTimer();
    void flushBatch();
    void reportNow(bool final);  // batch, status, KPIs and console at once (a pause, a step, a stop)
    void emitStatus();
    void emitKpi();
    void emitConsole(bool final);
    void emitSnapshots();
    void restartConsole();
    void configureKpi() { lanes_.configureKpi(kpiPeriods_); }

    std::shared_ptr<EditMailbox> mailbox_;
    SimController* ui_;  // lives on the UI thread; outlives the worker
    ConsoleSession console_;  // lane A's console and the session log
    SampleFanout fanout_{console_};
    LaneSet lanes_;
    SnapshotStore snapshots_;
    RunClock clock_;
    QTimer* timer_ = nullptr;  // child of this, lives on the worker thread

    RunState state_ = RunState::kPaused;
    std::uint64_t runId_ = 0;
    QElapsedTimer wall_;
    qint64 lastBatchNs_ = 0;
    qint64 lastStatusNs_ = 0;
    qint64 lastKpiNs_ = 0;
    bool flushSoon_ = false;  // an edit was applied: send its first samples without delay
    KpiMode kpiMode_ = KpiMode::kLastPeriods;
    double kpiPeriods_ = 5;
    std::vector<ScenarioEvent> events_;  // the exercise (validated, sorted)
};

}  // namespace heavelab::ui
