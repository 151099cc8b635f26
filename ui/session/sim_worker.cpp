// The worker thread's session driver: timer, tick and the controller's entry points
// (sim_worker.h); the pieces it drives live beside it in ui/session.
#include "ui/session/sim_worker.h"

#include <QTimer>

#include <cmath>
#include <exception>

#include "ui/session/background_jobs.h"
#include "ui/session/edit_mailbox.h"
#include "ui/session/exercise_timeline.h"
#include "ui/session/messages.h"
#include "ui/session/run_record.h"
#include "ui/session/sim_controller.h"

namespace heavelab::ui {
namespace {

constexpr qint64 kBatchPeriodNs = 25'000'000;  // extents to the UI at ~40 Hz
constexpr qint64 kStatusPeriodNs = 100'000'000;
constexpr qint64 kKpiPeriodNs = 500'000'000;

}  // namespace

SimWorker::SimWorker(std::shared_ptr<EditMailbox> mailbox, QString recordDir, SimController* ui)
    : mailbox_(std::move(mailbox)), ui_(ui), lanes_(std::move(recordDir), *this) {}

SimWorker::~SimWorker() = default;

QString SimWorker::laneRecordDir(const QString& recordDir, int lane) { return LaneSet::recordDirOf(recordDir, lane); }

void SimWorker::initialize(const Params& params) {
    wall_.start();
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &SimWorker::tick);
    try {
        lanes_.add(params, events_);
    } catch (const std::exception& e) {
        // fall back to the defaults so the window always has a model
        lanes_.clear();
        lanes_.add(Params(), events_);
        toUi(&SimController::deliverParamsRejected,
             paramsReport(0, EditEffect::kNone, kAllKeys, lanes_.a().params, shortMessage(e.what()), 0));
    }
    newRun();
    reportAll();
    emitStatus();
}

void SimWorker::shutdown() {
    // runs on the worker thread: each Simulation dies on the thread that created it
    if (timer_ != nullptr) timer_->stop();
    delete timer_;
    timer_ = nullptr;
    lanes_.clear();  // removes the record files
    state_ = RunState::kPaused;
}

void SimWorker::reportAll() {
    for (const auto& l : lanes_)
        toUi(&SimController::deliverParamsApplied,
             paramsReport(l->index, EditEffect::kRestarted, kAllKeys, l->params, {}, 0, &l->base));
}

void SimWorker::report(const EditReport& r) {
    toUi(r.applied ? &SimController::deliverParamsApplied : &SimController::deliverParamsRejected, r.report);
}

void SimWorker::restartAll() {
    if (state_ == RunState::kFailed) state_ = RunState::kPaused;
    mailbox_->take();  // edits aimed at the old lanes are void
    newRun();
    if (state_ == RunState::kRunning) start();  // re-arms the paced clock at t = 0
}

void SimWorker::loadParams(int lane, const Params& params) { loadScenario(lane, params, events_); }

void SimWorker::loadScenario(int lane, const Params& params, std::vector<ScenarioEvent> events) {
    if (!ready() || !lanes_.has(lane)) return;
    try {
        lanes_.load(lane, params, &events);
    } catch (const std::exception& e) {
        toUi(&SimController::deliverParamsRejected, paramsReport(lane, EditEffect::kNone, kAllKeys,
                                                                 lanes_[static_cast<std::size_t>(lane)].params,
                                                                 shortMessage(e.what()), 0));
        return;
    }
    if (lane == 0) events_ = EventSchedule(std::move(events)).events();  // sorted (stable)
    restartAll();
    reportAll();
    emitStatus();
}

void SimWorker::addLane(const Params& params) {
    if (!ready() || lanes_.count() >= kMaxLanes) return;
    try {
        lanes_.add(params, events_);
    } catch (const std::exception& e) {
        const int n = lanes_.count();
        toUi(&SimController::deliverParamsRejected,
             paramsReport(n, EditEffect::kNone, kAllKeys, params,
                          QStringLiteral("lane %1 not added: %2").arg(laneName(n), shortMessage(e.what())), 0));
        return;
    }
    lanesChanged();
}

void SimWorker::removeLane(int lane) {
    if (lane <= 0 || lane >= lanes_.count()) return;
    lanes_.remove(lane);
    lanesChanged();
}

void SimWorker::lanesChanged() {
    lanes_.resetKeepingParams();
    restartAll();
    toUi(&SimController::deliverParamsApplied,
         paramsReport(-1, EditEffect::kRestarted, kAllKeys, lanes_.a().params, {}, 0));
    reportAll();
    emitStatus();
}

void SimWorker::start() {
    if (!ready()) return;
    const double t = lanes_.simA().time();
    if (state_ == RunState::kFailed) {
        toUi(&SimController::deliverRunFailed,
             QStringLiteral("The run failed at t = %1 s; press Reset to start again.").arg(t, 0, 'f', 3), t);
        return;
    }
    const double dt = lanes_.a().params[P::dt_out];
    if (clock_.atEnd(t, dt)) {  // the exercise is over: Reset or a backtrack runs it again
        reportNow(true);
        toUi(&SimController::deliverStopTimeReached, t);
        return;
    }
    clock_.start(t, dt, wall_.nsecsElapsed());
    state_ = RunState::kRunning;
    updateTimer();
    emitStatus();
}

void SimWorker::pause() {
    if (state_ == RunState::kRunning) state_ = RunState::kPaused;
    updateTimer();
    reportNow(false);
}

void SimWorker::step() {
    if (!ready() || state_ == RunState::kFailed) return;
    if (state_ == RunState::kRunning) pause();
    drainEdits();
    advanceUntil(clock_.stepTarget(lanes_.simA().time(), lanes_.a().params[P::dt_out]),
                 wall_.nsecsElapsed() + 1'000'000'000);
    reportNow(false);
}

void SimWorker::reset() {
    if (!ready()) return;
    drainEdits();
    try {
        lanes_.resetFromBase();  // the exercise starts over: events and faults triggered now are undone
    } catch (const std::exception& e) {
        fail(shortMessage(e.what()), 0.0);
        return;
    }
    if (state_ == RunState::kFailed) state_ = RunState::kPaused;
    newRun();
    if (state_ == RunState::kRunning) start();  // re-arms the paced clock at t = 0
    reportAll();  // the events' keys are back at their start values
    emitStatus();
}

void SimWorker::setSpeed(double speed) {
    clock_.setSpeed(speed, ready() ? lanes_.simA().time() : 0.0);
    updateTimer();
    emitStatus();
}

void SimWorker::setStopTime(double t) {
    clock_.setStopTime(t);
    emitStatus();
}

void SimWorker::setKpiPeriods(double periods) {
    kpiPeriods_ = std::max(1.0, periods);
    configureKpi();
    emitKpi();
}

void SimWorker::setKpiMode(KpiMode mode) {
    kpiMode_ = mode;
    emitKpi();
}

void SimWorker::requestKpi() { emitKpi(); }

void SimWorker::newRun() {
    ++runId_;
    // the trainee's actions belonged to the old run: lane A's schedule is the exercise's again
    // (the sim is at t = 0, before its first sample: setting it re-initialises nothing)
    if (ready() && !console_.log().traineeEvents.empty() && lanes_.simA().sampleIndex() < 0)
        lanes_.simA().setEventSchedule(EventSchedule(events_));
    console_.clearLog();
    lanes_.beginRun(runId_, events_);
    snapshots_.clear();  // a snapshot belongs to the run it was taken in
    emitSnapshots();
    restartConsole();
    configureKpi();
    clock_.rearm(0.0, wall_.nsecsElapsed());
    // emit the t = 0 samples at once so the charts show the new equilibria
    if (auto f = lanes_.advanceTo(0.0)) fail(f->what, f->t);
    flushBatch();
    emitKpi();
    emitConsole(false);  // the console before Start: the scenario's setpoint and compensation state
}

void SimWorker::drainEdits() {
    if (!ready()) return;
    const auto edits = mailbox_->take();
    if (edits.empty()) return;
    const EditResult r = applyEdits(edits, lanes_, console_, state_ == RunState::kFailed, simTime());
    for (const EditReport& e : r.before) report(e);
    if (!r.toModels) return;
    if (r.restart) {
        flushBatch();  // the old run's last extents go out under the old runId
        // from t = 0 again: the start parameters with the edits, the events to come
        lanes_.resetFromBase();
        newRun();
    } else {
        configureKpi();
    }
    flushSoon_ = true;  // the first samples with the edit go out at the next tick
    if (state_ != RunState::kRunning) flushBatch();  // paused: its marker now (no tick comes)
    for (const ParamsReport& p : appliedReports(r, lanes_)) toUi(&SimController::deliverParamsApplied, p);
    emitStatus();
}

void SimWorker::updateTimer() {
    if (timer_ == nullptr) return;
    if (state_ != RunState::kRunning) {
        timer_->stop();  // paused: no CPU at all; edits arrive through drainEdits() nudges
        return;
    }
    const int interval = clock_.intervalMs();
    if (!timer_->isActive() || timer_->interval() != interval) {
        timer_->setTimerType(Qt::PreciseTimer);
        timer_->start(interval);
    }
}

void SimWorker::tick() {
    drainEdits();
    if (state_ != RunState::kRunning || !ready()) return;
    const RunClock::Tick goal = clock_.beginTick(wall_.nsecsElapsed());
    if (!advanceUntil(goal.target, goal.deadlineNs)) return;
    const double dt = lanes_.a().params[P::dt_out];
    clock_.endTick(goal, lanes_.simA().time(), dt);
    const qint64 after = wall_.nsecsElapsed();
    clock_.measure(lanes_.simA().time(), after);
    if (clock_.atStop(lanes_.simA().time(), dt)) {
        state_ = RunState::kPaused;
        updateTimer();
        reportNow(true);
        toUi(&SimController::deliverStopTimeReached, lanes_.simA().time());
        return;
    }
    if (flushSoon_ || after - lastBatchNs_ >= kBatchPeriodNs) flushBatch();
    flushSoon_ = false;
    if (after - lastStatusNs_ >= kStatusPeriodNs) emitStatus();
    if (fanout_.kpiDirty() && after - lastKpiNs_ >= kKpiPeriodNs) emitKpi();
    if (console_.due(after)) emitConsole(false);
}

bool SimWorker::advanceUntil(double target, qint64 deadlineNs) {
    if (auto f = lanes_.advanceUntil(target, deadlineNs, wall_)) {
        fail(f->what, f->t);
        return false;
    }
    return true;
}

void SimWorker::onSample(Lane& lane, const Sample& s) { fanout_.onSample(lane, s); }

void SimWorker::fail(const QString& what, double t) {
    flushBatch();  // the last good data stays on screen
    state_ = RunState::kFailed;
    updateTimer();
    emitStatus();
    toUi(&SimController::deliverRunFailed, what, t);
}

void SimWorker::reportNow(bool final) {
    flushBatch();
    emitStatus();
    emitKpi();
    emitConsole(final);
}

void SimWorker::flushBatch() {
    lastBatchNs_ = wall_.nsecsElapsed();
    for (const SimBatch& b : SampleFanout::takeBatches(lanes_)) toUi(&SimController::deliverBatchReady, b);
}

void SimWorker::emitStatus() {
    lastStatusNs_ = wall_.nsecsElapsed();
    RunStatus st;
    st.state = state_;
    st.lanes = lanes_.count();
    st.runId = runId_;
    st.simTime = ready() ? simTime() : 0.0;
    st.realTimeFactor = clock_.realTimeFactor();
    st.speed = clock_.speed();
    st.stopTime = clock_.effectiveStop();
    st.exerciseEnd = clock_.endTime();
    st.samples = ready() ? lanes_.a().samples : 0;
    lanes_.recordStatus(st);
    st.warnings = fanout_.takeWarnings();
    if (ready()) st.stats = lanes_.simA().stats();
    toUi(&SimController::deliverStatusChanged, st);
}

void SimWorker::emitKpi() {
    lastKpiNs_ = wall_.nsecsElapsed();
    fanout_.clearKpiDirty();
    for (const KpiResult& r : lanes_.kpis(kpiMode_, runId_)) toUi(&SimController::deliverKpiReady, r);
}

void SimWorker::exportCsv(const QString& path, std::shared_ptr<std::atomic<bool>> cancel) {
    if (!ready()) {
        toUi(&SimController::deliverCsvExported, path, false, QStringLiteral("no run data"));
        return;
    }
    const auto progress = [c = ui_](long done, long total) { post(c, &SimController::deliverCsvProgress, done, total); };
    const auto done = [c = ui_](const QString& p, bool ok, const QString& m) {
        post(c, &SimController::deliverCsvExported, p, ok, m);
    };
    startCsvExport(lanes_, path, std::move(cancel), progress, done);
}

}  // namespace heavelab::ui
