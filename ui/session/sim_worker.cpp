#include "ui/session/sim_worker.h"

#include <QThreadPool>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <exception>

#include "model/plausibility.h"
#include "ui/session/edit_mailbox.h"
#include "ui/session/messages.h"
#include "ui/session/run_record.h"

namespace heavelab::ui {
namespace {

constexpr qint64 kBatchPeriodNs = 25'000'000;   // extents to the UI at ~40 Hz
constexpr qint64 kStatusPeriodNs = 100'000'000;
constexpr qint64 kKpiPeriodNs = 500'000'000;
constexpr qint64 kRtfPeriodNs = 500'000'000;
constexpr qint64 kFirstRtfPeriodNs = 100'000'000;  // right after a (re)start: a first figure soon
constexpr double kMaxChunk = 0.5;               // s of simulated time per advanceTo call
constexpr double kMaxWallStep = 0.1;            // after a stall, do not try to catch up

// The output grid point at or below t (the model emits samples t_k = k dt_out <= t).
double gridFloor(double t, double dt) { return std::floor(t / dt + 1e-9) * dt; }

QStringList keyNames(const std::vector<std::pair<P, double>>& edits) {
    QStringList keys;
    for (const auto& e : edits) keys << qstr(paramSpec(e.first).key);
    return keys;
}

}  // namespace

class SimWorker::Sink : public SampleSink {
public:
    explicit Sink(SimWorker& w) : w_(w) {}
    void onSample(const Sample& s) override { w_.onSample(s); }

private:
    SimWorker& w_;
};

SimWorker::SimWorker(std::shared_ptr<EditMailbox> mailbox, QString recordDir)
    : mailbox_(std::move(mailbox)), recordDir_(std::move(recordDir)) {}

SimWorker::~SimWorker() = default;

Params SimWorker::runParams(const Params& p) const {
    Params r = p;
    r.setRaw(P::t_end, kOpenEndTime);
    return r;
}

void SimWorker::initialize(const Params& params) {
    wall_.start();
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &SimWorker::tick);
    record_ = std::make_unique<RecordWriter>(recordDir_);
    sink_ = std::make_unique<Sink>(*this);
    try {
        params_ = params;
        sim_ = std::make_unique<Simulation>(runParams(params_));
    } catch (const std::exception& e) {
        // fall back to the defaults so the window always has a model
        params_ = Params();
        sim_ = std::make_unique<Simulation>(runParams(params_));
        emit paramsRejected({EditEffect::kNone, {QStringLiteral("*")}, params_, shortMessage(e.what()), 0});
    }
    newRun();
    emit paramsApplied({EditEffect::kRestarted, {QStringLiteral("*")}, params_, {}, 0});
    emitStatus();
}

void SimWorker::shutdown() {
    // runs on the worker thread: the Simulation dies on the thread that created it
    if (timer_ != nullptr) timer_->stop();
    delete timer_;
    timer_ = nullptr;
    sim_.reset();
    record_.reset();  // removes the record files
    state_ = RunState::kPaused;
}

void SimWorker::loadParams(const Params& params) {
    if (!sim_) return;
    try {
        sim_->reset(runParams(params));
    } catch (const std::exception& e) {
        emit paramsRejected({EditEffect::kNone, {QStringLiteral("*")}, params_, shortMessage(e.what()), 0});
        return;
    }
    params_ = params;
    mailbox_->take();  // edits aimed at the old scenario are void
    if (state_ == RunState::kFailed) state_ = RunState::kPaused;
    newRun();
    emit paramsApplied({EditEffect::kRestarted, {QStringLiteral("*")}, params_, {}, 0});
    emitStatus();
}

void SimWorker::start() {
    if (!sim_) return;
    if (state_ == RunState::kFailed) {
        emit runFailed(QStringLiteral("The run failed at t = %1 s; press Reset to start again.")
                           .arg(sim_->time(), 0, 'f', 3),
                       sim_->time());
        return;
    }
    if (sim_->time() >= stopTime_ - 0.5 * params_[P::dt_out]) stopTime_ = kNoStopTime;
    state_ = RunState::kRunning;
    targetTime_ = sim_->time();
    lastTickNs_ = wall_.nsecsElapsed();
    rtfWallNs_ = lastTickNs_;
    rtfSimTime_ = sim_->time();
    updateTimer();
    emitStatus();
}

void SimWorker::pause() {
    if (state_ == RunState::kRunning) state_ = RunState::kPaused;
    updateTimer();
    flushBatch();
    emitStatus();
    emitKpi();
}

void SimWorker::step() {
    if (!sim_ || state_ == RunState::kFailed) return;
    if (state_ == RunState::kRunning) pause();
    drainEdits();
    const double dt = params_[P::dt_out];
    const double target = gridFloor(std::min(sim_->time() + std::max(kStepSeconds, dt), stopTime_), dt);
    advanceUntil(target, wall_.nsecsElapsed() + 1'000'000'000);
    flushBatch();
    emitStatus();
    emitKpi();
}

void SimWorker::reset() {
    if (!sim_) return;
    drainEdits();
    try {
        sim_->reset(runParams(params_));
    } catch (const std::exception& e) {
        fail(shortMessage(e.what()), 0.0);
        return;
    }
    if (state_ == RunState::kFailed) state_ = RunState::kPaused;
    newRun();
    if (state_ == RunState::kRunning) start();  // re-arms the paced clock at t = 0
    emitStatus();
}

void SimWorker::setSpeed(double speed) {
    speed_ = speed > 0 ? speed : 1.0;
    targetTime_ = sim_ ? sim_->time() : 0.0;
    updateTimer();
    emitStatus();
}

void SimWorker::setStopTime(double t) {
    stopTime_ = (t > 0) ? t : kNoStopTime;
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

void SimWorker::exportCsv(const QString& path, std::shared_ptr<std::atomic<bool>> cancel) {
    if (!sim_) {
        emit csvExported(path, false, QStringLiteral("no run data"));
        return;
    }
    const RunRecipe recipe = recipe_;
    const long rows = sim_->sampleIndex() + 1;
    QThreadPool::globalInstance()->start([this, recipe, rows, path, cancel] {
        // a pool thread: emits only (queued to the controller), touches no member
        const QString err = writeRecipeCsv(
            recipe, rows, path, [this](long done, long total) { emit csvProgress(done, total); },
            *cancel);
        emit csvExported(path, err.isEmpty(), err);
    });
}

void SimWorker::configureKpi() {
    kpi_.configure(kpiPeriods_, kpiPeriod(params_), params_[P::dt_out]);
}

void SimWorker::newRun() {
    ++runId_;
    samples_ = 0;
    pending_ = SimBatch{};
    pending_.runId = runId_;
    pending_.dt = params_[P::dt_out];
    reversals_.reset();
    liftOffs_.reset();
    kpi_.clear();
    configureKpi();
    scenarioKpi_.configure(params_);
    record_->begin(runId_);
    recipe_ = RunRecipe{runParams(params_), {}};
    targetTime_ = 0;
    rtfWallNs_ = wall_.nsecsElapsed();
    rtfSimTime_ = 0;
    // emit the t = 0 sample at once so the charts show the new equilibrium
    advanceTo(0.0);
    flushBatch();
    emitKpi();
}

void SimWorker::drainEdits() {
    if (!sim_) return;
    auto edits = mailbox_->take();
    if (edits.empty()) return;

    Params next = params_;
    QStringList keys;
    QString refused;
    for (const auto& [id, value] : edits) {
        try {
            next.set(id, value);
            keys << qstr(paramSpec(id).key);
        } catch (const std::exception& e) {
            refused += shortMessage(e.what()) + QLatin1Char('\n');
        }
    }
    const double t = std::max(0.0, sim_->time());
    if (keys.isEmpty()) {
        emit paramsRejected({EditEffect::kNone, {}, params_, refused.trimmed(), t});
        return;
    }
    if (state_ == RunState::kFailed) {
        // the failed run cannot continue; the edit takes effect at Reset
        try {
            next.validate();
        } catch (const std::exception& e) {
            emit paramsRejected({EditEffect::kNone, keys, params_, shortMessage(e.what()), t});
            return;
        }
        params_ = next;
        emit paramsApplied({EditEffect::kNone, keys, params_, refused.trimmed(), t});
        return;
    }
    EditEffect effect = EditEffect::kNone;
    try {
        effect = sim_->setParams(runParams(next));
    } catch (const std::exception& e) {
        emit paramsRejected({EditEffect::kNone, keys, params_,
                             QStringLiteral("%1 not applied: %2")
                                 .arg(keyNames(edits).join(QStringLiteral(", ")), shortMessage(e.what())),
                             t});
        return;
    }
    const bool periodChanged = kpiPeriod(next) != kpiPeriod(params_) ||
                               next[P::dt_out] != params_[P::dt_out];
    params_ = next;
    if (effect == EditEffect::kRestarted) {
        flushBatch();   // the old run's last extent goes out under the old runId
        newRun();
    } else {
        if (periodChanged) configureKpi();
        // the metric window of the CLI no longer describes this run; keep collecting anyway
        recipe_.edits.push_back({sim_->sampleIndex(), runParams(params_)});
        pending_.markers.push_back({t, 0.0, MarkerKind::kEdit, keys.join(QStringLiteral(", "))});
    }
    flushSoon_ = true;  // the first samples with the edit go out at the next tick
    emit paramsApplied({effect, keys, params_, refused.trimmed(), effect == EditEffect::kRestarted ? 0.0 : t});
    emitStatus();
}

void SimWorker::updateTimer() {
    if (timer_ == nullptr) return;
    if (state_ != RunState::kRunning) {
        timer_->stop();  // paused: no CPU at all; edits arrive through drainEdits() nudges
        return;
    }
    const int interval = std::isinf(speed_) ? 0 : static_cast<int>(kTickIntervalMs);
    if (!timer_->isActive() || timer_->interval() != interval) {
        timer_->setTimerType(Qt::PreciseTimer);
        timer_->start(interval);
    }
}

void SimWorker::measureRtf(qint64 now) {
    const qint64 period = sim_->time() - rtfSimTime_ < 1.0 && rtf_ == 0 ? kFirstRtfPeriodNs : kRtfPeriodNs;
    if (now - rtfWallNs_ < period) return;
    const double ds = sim_->time() - rtfSimTime_;
    if (ds > 0) rtf_ = ds / (static_cast<double>(now - rtfWallNs_) * 1e-9);
    rtfWallNs_ = now;
    rtfSimTime_ = sim_->time();
}

void SimWorker::tick() {
    drainEdits();
    if (state_ != RunState::kRunning || !sim_) return;
    const qint64 now = wall_.nsecsElapsed();
    const double wallDt = std::min(static_cast<double>(now - lastTickNs_) * 1e-9, kMaxWallStep);
    lastTickNs_ = now;

    const bool fastest = std::isinf(speed_);
    double target = fastest ? stopTime_ : targetTime_ + speed_ * wallDt;
    target = std::min(target, stopTime_);
    const qint64 deadline = now + (fastest ? kMaxTickBudgetNs : kTickBudgetNs);
    if (!advanceUntil(target, deadline)) return;
    // paced: keep the sub-sample remainder, but if the CPU cap stopped us short, drop the
    // deficit instead of racing to catch up later
    const bool behind = target - sim_->time() > params_[P::dt_out];
    targetTime_ = (fastest || behind) ? sim_->time() : target;

    const qint64 after = wall_.nsecsElapsed();
    measureRtf(after);
    if (sim_->time() >= stopTime_ - 0.5 * params_[P::dt_out]) {
        state_ = RunState::kPaused;
        updateTimer();
        flushBatch();
        emitStatus();
        emitKpi();
        emit stopTimeReached(sim_->time());
        return;
    }
    if (flushSoon_ || after - lastBatchNs_ >= kBatchPeriodNs) flushBatch();
    flushSoon_ = false;
    if (after - lastStatusNs_ >= kStatusPeriodNs) emitStatus();
    if (kpiDirty_ && after - lastKpiNs_ >= kKpiPeriodNs) emitKpi();
}

bool SimWorker::advanceTo(double t) {
    try {
        sim_->advanceTo(t, *sink_);
        return true;
    } catch (const SimulationError& e) {
        fail(shortMessage(e.what()), e.time());
    } catch (const std::exception& e) {
        fail(shortMessage(e.what()), sim_->time());
    }
    return false;
}

bool SimWorker::advanceUntil(double target, qint64 deadlineNs) {
    const double dt = params_[P::dt_out];
    for (;;) {
        const double t = sim_->time();
        if (sim_->sampleIndex() >= 0 && t >= target - 0.5 * dt) return true;
        // a chunk always covers at least one output interval, or a coarse dt_out would stall
        double next = std::min(target, t + std::max(kMaxChunk, dt));
        next = std::max(gridFloor(next, dt), 0.0);
        if (sim_->sampleIndex() >= 0 && next <= t) return true;
        if (next > kOpenEndTime) {
            fail(QStringLiteral("reached the end of the open-ended run"), t);
            return false;
        }
        if (!advanceTo(next)) return false;
        if (wall_.nsecsElapsed() >= deadlineNs) return true;
    }
}

void SimWorker::onSample(const Sample& s) {
    record_->append(s);
    const long k = samples_++;
    if (k == 0)
        for (std::size_t i = 0; i < kSignalCount; ++i)
            pending_.staticRow[i] = static_cast<float>(signalTable()[i].read(s));
    if (auto m = reversals_.feed(s.t, s.s.stroke)) pending_.markers.push_back(*m);
    if (auto m = liftOffs_.feed(s.t, s.s.bitLoad)) pending_.markers.push_back(*m);
    const MetricSample ms = toMetricSample(s.s);
    kpi_.push(k, ms);
    scenarioKpi_.push(k, ms);
    warnings_ |= checkPlausibility(sim_->constants(), s.s);
    kpiDirty_ = true;
}

void SimWorker::fail(const QString& what, double t) {
    flushBatch();  // the last good data stays on screen
    state_ = RunState::kFailed;
    updateTimer();
    emitStatus();
    emit runFailed(what, t);
}

void SimWorker::flushBatch() {
    lastBatchNs_ = wall_.nsecsElapsed();
    record_->flush();
    if (record_->writtenRows() == pending_.rows && pending_.markers.empty()) return;
    pending_.firstRow = record_->firstRow();
    pending_.rows = record_->writtenRows();
    emit batchReady(pending_);
    pending_.markers.clear();
}

void SimWorker::emitStatus() {
    lastStatusNs_ = wall_.nsecsElapsed();
    RunStatus st;
    st.state = state_;
    st.runId = runId_;
    st.simTime = sim_ ? std::max(0.0, sim_->time()) : 0.0;
    st.realTimeFactor = rtf_;
    st.speed = speed_;
    st.stopTime = stopTime_;
    st.samples = samples_;
    if (record_) {
        st.recordBytes = record_->bytesOnDisk();
        st.recordTrimmed = record_->firstRow() > 0;
        st.recordError = record_->error();
    }
    st.warnings = warnings_;
    warnings_ = 0;
    if (sim_) st.stats = sim_->stats();
    emit statusChanged(st);
}

void SimWorker::emitKpi() {
    lastKpiNs_ = wall_.nsecsElapsed();
    if (!sim_) return;
    kpiDirty_ = false;
    const double fHf = params_[P::f_hf];
    const bool sub = params_.flag(P::sub_on);
    emit kpiReady(kpiMode_ == KpiMode::kScenarioWindow ? scenarioKpi_.compute(runId_, fHf, sub)
                                                       : kpi_.compute(runId_, fHf, sub));
}

}  // namespace heavelab::ui
