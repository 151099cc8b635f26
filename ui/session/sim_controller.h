// SimController: the UI-thread owner of the simulation thread and of the run store.
//
// THREADING:
//  * SimController lives on the UI (GUI) thread. It owns the record directory, a QThread and a
//    SimWorker moved onto it (the worker exclusively owns the heavelab::Simulation, see
//    sim_worker.h), and the RunStore (the UI's view of the run record). The controller never
//    touches the Simulation: commands are queued calls onto the worker, parameter edits go
//    through the EditMailbox (coalesced, latest value per key).
//  * Signals below are emitted on the UI thread (queued from the worker) and carry value
//    types only. runStore() is updated before batchReady() is re-emitted.
//  * Shutdown: stops the worker's timer and destroys the Simulation on the worker thread
//    (blocking queued call, at most one ~15 ms chunk), then quits and waits for the thread; a
//    running CSV export is cancelled and waited for. The record directory goes last.
#pragma once

#include <QObject>
#include <QThread>

#include <array>
#include <atomic>
#include <memory>
#include <vector>

#include "model/run/events.h"

#include "model/io/scenario.h"
#include "ui/session/console_types.h"
#include "ui/session/record_directory.h"
#include "ui/session/run_store.h"
#include "ui/session/session_file.h"
#include "ui/session/session_types.h"

namespace heavelab::ui {

class EditMailbox;
class SimWorker;

class SimController : public QObject {
    Q_OBJECT
public:
    // recordBase: parent of the record directory; empty = the user's cache location.
    explicit SimController(const Params& initial = Params(), QObject* parent = nullptr,
                           const QString& recordBase = QString());
    ~SimController() override;
    SimController(const SimController&) = delete;
    SimController& operator=(const SimController&) = delete;

    void start();
    void pause();
    void step();
    void reset();
    void setSpeed(double speed);       // factor, or kAsFastAsPossible
    void setStopTime(double t);        // kNoStopTime = never
    void setKpiPeriods(double periods);
    void setKpiMode(KpiMode mode);
    void requestKpi();
    // Coalesced: only the latest value per lane and key reaches the model at its next tick.
    void postEdit(int lane, P id, double value);
    void postEdit(P id, double value) { postEdit(0, id, value); }
    void loadParams(int lane, const Params& params);  // restarts every lane
    void loadParams(const Params& params) { loadParams(0, params); }
    void addLane(const Params& params);  // on lane A's sea; restarts every lane
    // The exercise (sim_worker.h): a scenario with its events (restarts every lane);
    // a new timeline for the run going on (future events follow it); a fault applied now; and
    // snapshots of the whole session with backtrack to one of them.
    void loadScenario(const Params& params, const std::vector<ScenarioEvent>& events);
    void setEvents(const std::vector<ScenarioEvent>& events);
    void triggerNow(const ScenarioEvent& event);
    void takeSnapshot(const QString& name);
    void backtrack(int snapshotId);
    const std::vector<SnapshotInfo>& snapshots() const { return snapshots_; }
    void removeLane(int lane);
    // Asynchronous (recomputes the run on a pool thread): csvProgress(), then csvExported().
    void exportCsv(const QString& path);
    void cancelCsvExport();
    bool csvExportRunning() const { return csvCancel_ != nullptr; }

    // The driller's console (lane A): consoleReady() ~10 Hz while running; actions become exact
    // events of the run (SimWorker::applyConsoleAction).
    void postConsoleAction(const ConsoleAction& action);
    void setConsoleScenario(const Scenario& scenario);  // what the scorer judges (t_end, scoring)
    // Asynchronous: sessionSaved() when the file is written (the record is recomputed).
    void saveSession(const QString& path, const Scenario& meta, const SessionPeople& people);
    const ConsoleReport& lastConsole() const { return console_; }

    const RunStatus& status() const { return status_; }
    // what the model runs with, per lane (A = 0)
    const Params& params(int lane = 0) const { return params_[static_cast<std::size_t>(lane)]; }
    const RunStore& runStore(int lane = 0) const { return *stores_[static_cast<std::size_t>(lane)]; }
    int laneCount() const { return status_.lanes; }
    QString recordDirectory() const { return dir_.path(); }
    bool isRunning() const { return status_.state == RunState::kRunning; }
    // Stops the worker and joins the thread (idempotent; the destructor calls it).
    void shutdown();

signals:
    void batchReady(const heavelab::ui::SimBatch& batch);
    void statusChanged(const heavelab::ui::RunStatus& status);
    void kpiReady(const heavelab::ui::KpiResult& kpi);
    void paramsApplied(const heavelab::ui::ParamsReport& report);
    void paramsRejected(const heavelab::ui::ParamsReport& report);
    void runFailed(const QString& message, double simTime);
    void stopTimeReached(double simTime);
    void csvProgress(long done, long total);
    void csvExported(const QString& path, bool ok, const QString& message);
    void consoleReady(const heavelab::ui::ConsoleReport& report);
    void sessionSaved(const QString& path, bool ok, const QString& message);
    void snapshotsChanged();

private:
    friend class SimWorker;
    // Called on the UI thread by the worker's queued reports: update the mirrors, then emit.
    void deliverBatchReady(const SimBatch& b);
    void deliverStatusChanged(const RunStatus& st);
    void deliverKpiReady(const KpiResult& r) { emit kpiReady(r); }
    void deliverParamsApplied(const ParamsReport& r);
    void deliverParamsRejected(const ParamsReport& r);
    void deliverRunFailed(const QString& m, double t) { emit runFailed(m, t); }
    void deliverStopTimeReached(double t) { emit stopTimeReached(t); }
    void deliverCsvProgress(long done, long total) { emit csvProgress(done, total); }
    void deliverCsvExported(const QString& path, bool ok, const QString& message);
    void deliverConsoleReady(const ConsoleReport& r) {
        console_ = r;
        emit consoleReady(r);
    }
    void deliverSessionSaved(const QString& path, bool ok, const QString& message) { emit sessionSaved(path, ok, message); }
    void deliverSnapshots(const std::vector<SnapshotInfo>& list) {
        snapshots_ = list;
        emit snapshotsChanged();
    }

    template <typename F>
    void post(F&& f);

    RecordDirectory dir_;
    std::shared_ptr<EditMailbox> mailbox_;
    QThread thread_;
    SimWorker* worker_ = nullptr;  // lives on thread_; deleted after the thread has finished
    std::array<std::unique_ptr<RunStore>, kMaxLanes> stores_;
    RunStatus status_;
    std::array<Params, kMaxLanes> params_;
    std::shared_ptr<std::atomic<bool>> csvCancel_;  // non-null while an export runs
    ConsoleReport console_;
    std::vector<SnapshotInfo> snapshots_;           // the worker's, oldest first
};

}  // namespace heavelab::ui
