#include "ui/session/sim_controller.h"

#include <QMetaObject>
#include <QThreadPool>

#include "ui/session/edit_mailbox.h"
#include "ui/session/sim_worker.h"

namespace heavelab::ui {

template <typename F>
void SimController::post(F&& f) {
    if (worker_ != nullptr) QMetaObject::invokeMethod(worker_, std::forward<F>(f), Qt::QueuedConnection);
}

SimController::SimController(const Params& initial, QObject* parent, const QString& recordBase)
    : QObject(parent), dir_(recordBase), mailbox_(std::make_shared<EditMailbox>()) {
    params_.fill(initial);
    for (int i = 0; i < kMaxLanes; ++i)
        stores_[static_cast<std::size_t>(i)] = std::make_unique<RunStore>(SimWorker::laneRecordDir(dir_.path(), i));
    qRegisterMetaType<SimBatch>();
    qRegisterMetaType<RunStatus>();
    qRegisterMetaType<KpiResult>();
    qRegisterMetaType<ParamsReport>();
    qRegisterMetaType<Params>();
    qRegisterMetaType<ConsoleReport>();

    worker_ = new SimWorker(mailbox_, dir_.path(), this);
    worker_->moveToThread(&thread_);
    thread_.setObjectName(QStringLiteral("heavelab-sim"));

    thread_.start();
    // the Simulation is created on the worker thread
    post([w = worker_, initial] { w->initialize(initial); });
}

SimController::~SimController() { shutdown(); }

void SimController::deliverBatchReady(const SimBatch& b) {
    if (b.lane < 0 || b.lane >= kMaxLanes) return;
    stores_[static_cast<std::size_t>(b.lane)]->apply(b);
    emit batchReady(b);
}

void SimController::deliverStatusChanged(const RunStatus& st) {
    status_ = st;
    for (int i = st.lanes; i < kMaxLanes; ++i) stores_[static_cast<std::size_t>(i)]->clear();
    emit statusChanged(st);
}

void SimController::deliverParamsApplied(const ParamsReport& r) {
    if (r.lane >= 0 && r.lane < kMaxLanes) params_[static_cast<std::size_t>(r.lane)] = r.params;
    emit paramsApplied(r);
}

void SimController::deliverParamsRejected(const ParamsReport& r) {
    // a refused new lane carries parameters the model does not run: no mirror for those
    if (r.lane >= 0 && r.lane < laneCount()) params_[static_cast<std::size_t>(r.lane)] = r.params;
    emit paramsRejected(r);
}

void SimController::deliverCsvExported(const QString& path, bool ok, const QString& message) {
    csvCancel_.reset();
    emit csvExported(path, ok, message);
}

void SimController::shutdown() {
    if (worker_ == nullptr) return;
    if (csvCancel_) csvCancel_->store(true);
    if (thread_.isRunning()) {
        // runs between two ticks; a tick lasts at most ~15 ms of integration
        QMetaObject::invokeMethod(worker_, [w = worker_] { w->shutdown(); },
                                  Qt::BlockingQueuedConnection);
        thread_.quit();
        thread_.wait();
    }
    QThreadPool::globalInstance()->waitForDone();  // a cancelled export stops within one chunk
    delete worker_;  // the thread has finished: safe to delete from here
    worker_ = nullptr;
    for (auto& st : stores_) st->clear();  // unmap before the directory goes
}

void SimController::start() { post([w = worker_] { w->start(); }); }
void SimController::pause() { post([w = worker_] { w->pause(); }); }
void SimController::step() { post([w = worker_] { w->step(); }); }
void SimController::reset() { post([w = worker_] { w->reset(); }); }
void SimController::setSpeed(double speed) { post([w = worker_, speed] { w->setSpeed(speed); }); }
void SimController::setStopTime(double t) { post([w = worker_, t] { w->setStopTime(t); }); }
void SimController::requestKpi() { post([w = worker_] { w->requestKpi(); }); }
void SimController::setKpiMode(KpiMode mode) { post([w = worker_, mode] { w->setKpiMode(mode); }); }

void SimController::setKpiPeriods(double periods) {
    post([w = worker_, periods] { w->setKpiPeriods(periods); });
}

void SimController::postConsoleAction(const ConsoleAction& action) {
    post([w = worker_, action] { w->applyConsoleAction(action); });
}

void SimController::setConsoleScenario(const Scenario& scenario) {
    post([w = worker_, scenario] { w->setConsoleScenario(scenario); });
}

void SimController::saveSession(const QString& path, const Scenario& meta, const SessionPeople& people) {
    post([w = worker_, path, meta, people] { w->saveSession(path, meta, people); });
}

void SimController::postEdit(int lane, P id, double value) {
    mailbox_->post(lane, id, value);
    // nudge: applies the edit promptly also while paused (the tick drains it otherwise)
    post([w = worker_] { w->drainEdits(); });
}

void SimController::loadParams(int lane, const Params& params) {
    post([w = worker_, lane, params] { w->loadParams(lane, params); });
}

void SimController::addLane(const Params& params) {
    post([w = worker_, params] { w->addLane(params); });
}

void SimController::loadScenario(const Params& params, const std::vector<ScenarioEvent>& events) {
    post([w = worker_, params, events] { w->loadScenario(0, params, events); });
}

void SimController::setEvents(const std::vector<ScenarioEvent>& events) {
    post([w = worker_, events] { w->setEvents(events); });
}

void SimController::triggerNow(const ScenarioEvent& event) {
    post([w = worker_, event] { w->triggerNow(event); });
}

void SimController::takeSnapshot(const QString& name) {
    post([w = worker_, name] { w->takeSnapshot(name); });
}

void SimController::backtrack(int snapshotId) {
    post([w = worker_, snapshotId] { w->backtrack(snapshotId); });
}

void SimController::removeLane(int lane) {
    post([w = worker_, lane] { w->removeLane(lane); });
}

void SimController::exportCsv(const QString& path) {
    if (csvCancel_) {
        emit csvExported(path, false, QStringLiteral("another CSV export is still running"));
        return;
    }
    csvCancel_ = std::make_shared<std::atomic<bool>>(false);
    post([w = worker_, path, c = csvCancel_] { w->exportCsv(path, c); });
}

void SimController::cancelCsvExport() {
    if (csvCancel_) csvCancel_->store(true);
}

}  // namespace heavelab::ui
