// SimController: the UI-thread owner of the simulation thread.
//
// THREADING:
//  * SimController lives on the UI (GUI) thread. It owns a QThread and a SimWorker moved onto
//    it; the worker exclusively owns the heavelab::Simulation (see sim_worker.h). The
//    controller never touches the Simulation: commands are queued calls onto the worker,
//    parameter edits go through the EditMailbox (coalesced, latest value per key).
//  * Signals below are emitted on the UI thread (queued from the worker) and carry value
//    types only. All widgets and chart objects are UI-thread-only.
//  * Shutdown: the destructor stops the worker's timer and destroys the Simulation on the
//    worker thread (blocking queued call, at most one ~15 ms chunk), then quits and waits for
//    the thread. Closing the window while running at full speed returns well within 2 s.
#pragma once

#include <QObject>
#include <QThread>

#include <memory>

#include "ui/sim_types.h"

namespace heavelab::ui {

class EditMailbox;
class SimWorker;

class SimController : public QObject {
    Q_OBJECT
public:
    explicit SimController(const Params& initial = Params(), QObject* parent = nullptr);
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
    void requestKpi();
    // Coalesced: only the latest value per key reaches the model at its next tick.
    void postEdit(P id, double value);
    void loadParams(const Params& params);
    // Asynchronous: csvExported() reports the result.
    void exportCsv(const QString& path);

    // UI-side mirrors of the latest reports (updated before the signals are re-emitted).
    const RunStatus& status() const { return status_; }
    const Params& params() const { return params_; }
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
    void csvExported(const QString& path, bool ok, const QString& message);

private:
    template <typename F>
    void post(F&& f);

    std::shared_ptr<EditMailbox> mailbox_;
    QThread thread_;
    SimWorker* worker_ = nullptr;  // lives on thread_; deleted after the thread has finished
    RunStatus status_;
    Params params_;
};

}  // namespace heavelab::ui
