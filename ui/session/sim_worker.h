// SimWorker: drives the lanes of the session — one heavelab::Simulation each, A (the scenario)
// and up to two comparison lanes — in lockstep on the worker thread.
//
// LANES: every lane runs on lane A's sea (model/lanes.h: heave input and seed, t_end, metric
// window, dt_out are A's), so the same sea reaches every configuration by construction. The
// lanes advance to the same sample at every chunk. An edit that restarts one lane (re-balancing)
// restarts all of them at t = 0, and so does adding, removing or loading a lane: the lanes stay
// time-aligned on the same sea, and the charts compare like with like.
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
//  * CSV export: a copy of the run recipe is replayed on a QThreadPool thread (its own
//    Simulation); progress and the result come back as queued signals; cancel is an atomic.
//  * EXERCISE (issue 10): the worker owns the event schedule (events_, lane A's scenario's
//    events; every lane gets the same schedule: faults are part of the exercise) and the
//    snapshots. Each lane keeps two parameter sets: params (what the model runs with now, events
//    included) and base (start parameters + live edits, no events): Reset and re-balancing
//    edits restart from base, and the schedule applies again from t = 0. Scheduled events and
//    faults triggered now are markers of kind kEvent; live edits of kind kEdit (at the sample
//    time where the worker applied them).
//  * Snapshots: the full model state of every lane plus the worker's per-lane bookkeeping (run
//    recipe, detectors, KPI windows, markers) at a sample time. Backtrack restores them all and
//    starts a new run id whose record is the old record's rows up to the snapshot (copied), so
//    the charts and the CSV export continue from there; later snapshots are discarded with the
//    future they belonged to. Any restart at t = 0 discards every snapshot.
#pragma once

#include <QElapsedTimer>
#include <QMetaObject>
#include <QObject>
#include <QString>

#include <atomic>
#include <memory>
#include <vector>

#include "model/run/events.h"

#include "ui/session/console_types.h"
#include "ui/session/event_detectors.h"
#include "ui/session/kpi_window.h"
#include "ui/session/run_recipe.h"
#include "ui/session/session_file.h"
#include "ui/session/session_types.h"

class QTimer;

namespace heavelab::ui {
class SimController;
}

namespace heavelab::ui {

class ConsoleFeed;
class EditMailbox;
class RecordWriter;

class SimWorker : public QObject {
    Q_OBJECT
public:
    static constexpr qint64 kTickIntervalMs = 15;
    static constexpr qint64 kTickBudgetNs = 12'000'000;   // paced speeds: CPU cap per tick
    static constexpr qint64 kMaxTickBudgetNs = 15'000'000; // as fast as possible
    static constexpr double kStepSeconds = 0.1;            // "Step" advances this much
    // The live run is open-ended: the model runs with this t_end (the scenario's own t_end
    // is kept for saving and the scenario KPI window); stop times are handled here.
    static constexpr double kOpenEndTime = 1e6;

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

    // ---- the driller's console (issue 10), lane A
    // A trainee action becomes an event of the run at the next quiet output time
    // (Simulation::addEvent), so the run, its record and its score are exactly those of the same
    // scenario with the action written as an event (heavelab-cli run --score).
    void applyConsoleAction(const ConsoleAction& action);
    // Sets the scenario the console's scorer judges (its t_end and scoring section; the params
    // come from the run). Restarts the console feed.
    void setConsoleScenario(const Scenario& scenario);
    // Saves the current run of lane A as a session file (session_file.h): the header is taken
    // here, the record is recomputed from the recipe on a pool thread (float64, bit for bit the
    // live run). meta: id, title, description of the scenario.
    void saveSession(const QString& path, const Scenario& meta);

private:
    // Worker -> UI: a queued call of the controller's deliver...() on the UI thread. The report
    // signals are declared once, on the SimController; the worker has none of its own.
    template <typename... Args, typename... Values>
    void toUi(void (SimController::*deliver)(Args...), Values&&... values) const {
        QMetaObject::invokeMethod(
            ui_, [c = ui_, deliver, ... v = std::forward<Values>(values)] { (c->*deliver)(v...); },
            Qt::QueuedConnection);
    }

    class Sink;
    struct Lane;
    struct LaneSnapshot;
    struct Snapshot;
    void onScheduledEvent(Lane& lane, const ScenarioEvent& e, double t);
    void emitSnapshots();
    void tick();
    void onSample(Lane& lane, const Sample& s);
    void onEventApplied(Lane& lane, const ScenarioEvent& e, double t);
    void emitConsole(bool final);
    void restartConsole();
    Lane& a();
    Simulation& simA();
    bool ready() const { return !lanes_.empty(); }
    std::unique_ptr<Lane> makeLane(int index, const Params& params);
    void restartAll();
    void reportAll();
    // Advances towards target (s) until the grid point at or below it, or the deadline.
    // Returns false if the solver failed.
    bool advanceUntil(double target, qint64 deadlineNs);
    bool advanceTo(double t);
    void fail(const QString& what, double t);
    void newRun();           // fresh runId, empty record/markers/KPI windows, t = 0 sample
    void updateTimer();
    void flushBatch();
    void emitStatus();
    void emitKpi();
    void configureKpi();
    void measureRtf(qint64 now);
    Params runParams(const Params& p) const;

    std::shared_ptr<EditMailbox> mailbox_;
    QString recordDir_;
    SimController* ui_;  // lives on the UI thread; outlives the worker
    std::vector<std::unique_ptr<Lane>> lanes_;  // [0] = A
    QTimer* timer_ = nullptr;  // child of this, lives on the worker thread

    RunState state_ = RunState::kPaused;
    double speed_ = 1.0;
    double stopTime_ = kNoStopTime;
    double targetTime_ = 0;     // paced clock: where the run should be now, s
    std::uint64_t runId_ = 0;

    QElapsedTimer wall_;
    qint64 lastTickNs_ = 0;
    qint64 lastBatchNs_ = 0;
    qint64 lastStatusNs_ = 0;
    qint64 lastKpiNs_ = 0;
    qint64 rtfWallNs_ = 0;
    double rtfSimTime_ = 0;
    double rtf_ = 0;
    bool kpiDirty_ = false;
    bool flushSoon_ = false;   // an edit was applied: send its first samples without delay
    unsigned warnings_ = 0;    // plausibility flags (spec 13.3) since the last status, all lanes

    KpiMode kpiMode_ = KpiMode::kLastPeriods;
    double kpiPeriods_ = 5;

    // console (lane A): the feed, the trainee's events not yet applied and the session log
    std::unique_ptr<ConsoleFeed> console_;
    Scenario consoleScenario_;
    std::vector<ScenarioEvent> traineeEvents_;  // added by applyConsoleAction (this run)
    std::vector<SessionAction> actions_;        // applied trainee actions (this run)
    std::vector<SessionEdit> edits_;            // continued live edits of lane A (this run)
    qint64 lastConsoleNs_ = 0;
    struct ConsoleSnapshot {
        int id = 0;
        std::unique_ptr<ConsoleFeed> feed;
        std::vector<ScenarioEvent> traineeEvents;
        std::vector<SessionAction> actions;
        std::vector<SessionEdit> edits;
    };
    std::vector<ConsoleSnapshot> consoleSnapshots_;  // with snapshots_, same ids
    Sample firstSampleA_;                       // lane A's t = 0 sample (a late console restart)
    bool paramsChanged_ = false;                // an event changed lane parameters: report them
    std::vector<ScenarioEvent> events_;  // the exercise (validated, sorted)
    std::vector<Snapshot> snapshots_;
    int nextSnapshotId_ = 1;
};

}  // namespace heavelab::ui
