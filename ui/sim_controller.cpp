#include "ui/sim_controller.h"

#include <QMetaObject>

#include "ui/edit_mailbox.h"
#include "ui/sim_worker.h"

namespace heavelab::ui {

template <typename F>
void SimController::post(F&& f) {
    if (worker_ != nullptr) QMetaObject::invokeMethod(worker_, std::forward<F>(f), Qt::QueuedConnection);
}

SimController::SimController(const Params& initial, QObject* parent)
    : QObject(parent), mailbox_(std::make_shared<EditMailbox>()), params_(initial) {
    qRegisterMetaType<SimBatch>();
    qRegisterMetaType<RunStatus>();
    qRegisterMetaType<KpiResult>();
    qRegisterMetaType<ParamsReport>();
    qRegisterMetaType<Params>();

    worker_ = new SimWorker(mailbox_);
    worker_->moveToThread(&thread_);
    thread_.setObjectName(QStringLiteral("heavelab-sim"));

    // worker -> UI: queued (different threads), value types only
    connect(worker_, &SimWorker::batchReady, this, &SimController::batchReady);
    connect(worker_, &SimWorker::kpiReady, this, &SimController::kpiReady);
    connect(worker_, &SimWorker::runFailed, this, &SimController::runFailed);
    connect(worker_, &SimWorker::stopTimeReached, this, &SimController::stopTimeReached);
    connect(worker_, &SimWorker::csvExported, this, &SimController::csvExported);
    connect(worker_, &SimWorker::statusChanged, this, [this](const RunStatus& st) {
        status_ = st;
        emit statusChanged(st);
    });
    connect(worker_, &SimWorker::paramsApplied, this, [this](const ParamsReport& r) {
        params_ = r.params;
        emit paramsApplied(r);
    });
    connect(worker_, &SimWorker::paramsRejected, this, [this](const ParamsReport& r) {
        params_ = r.params;
        emit paramsRejected(r);
    });

    thread_.start();
    // the Simulation is created on the worker thread
    post([w = worker_, initial] { w->initialize(initial); });
}

SimController::~SimController() { shutdown(); }

void SimController::shutdown() {
    if (worker_ == nullptr) return;
    if (thread_.isRunning()) {
        // runs between two ticks; a tick lasts at most ~15 ms of integration
        QMetaObject::invokeMethod(worker_, [w = worker_] { w->shutdown(); },
                                  Qt::BlockingQueuedConnection);
        thread_.quit();
        thread_.wait();
    }
    delete worker_;  // the thread has finished: safe to delete from here
    worker_ = nullptr;
}

void SimController::start() { post([w = worker_] { w->start(); }); }
void SimController::pause() { post([w = worker_] { w->pause(); }); }
void SimController::step() { post([w = worker_] { w->step(); }); }
void SimController::reset() { post([w = worker_] { w->reset(); }); }
void SimController::setSpeed(double speed) { post([w = worker_, speed] { w->setSpeed(speed); }); }
void SimController::setStopTime(double t) { post([w = worker_, t] { w->setStopTime(t); }); }
void SimController::requestKpi() { post([w = worker_] { w->requestKpi(); }); }

void SimController::setKpiPeriods(double periods) {
    post([w = worker_, periods] { w->setKpiPeriods(periods); });
}

void SimController::postEdit(P id, double value) {
    mailbox_->post(id, value);
    // nudge: applies the edit promptly also while paused (the tick drains it otherwise)
    post([w = worker_] { w->drainEdits(); });
}

void SimController::loadParams(const Params& params) {
    post([w = worker_, params] { w->loadParams(params); });
}

void SimController::exportCsv(const QString& path) {
    post([w = worker_, path] { w->exportCsv(path); });
}

}  // namespace heavelab::ui
