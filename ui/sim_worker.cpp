#include "ui/sim_worker.h"

#include <QTimer>

#include <algorithm>
#include <cmath>
#include <exception>

#include "ui/csv_spool.h"
#include "ui/display_units.h"
#include "ui/edit_mailbox.h"

#include "model/plausibility.h"

namespace heavelab::ui {
namespace {

constexpr qint64 kBatchPeriodNs = 25'000'000;   // hand samples to the UI at ~40 Hz
constexpr qint64 kStatusPeriodNs = 100'000'000;
constexpr qint64 kKpiPeriodNs = 500'000'000;
constexpr qint64 kRtfPeriodNs = 500'000'000;
constexpr double kMaxChunk = 0.5;               // s of simulated time per advanceTo call
constexpr double kMaxWallStep = 0.1;            // after a stall, do not try to catch up
constexpr std::size_t kMaxPendingSamples = 130'000;  // never more than the UI history holds

// The output grid point at or below t (the model emits samples t_k = k dt_out <= t).
double gridFloor(double t, double dt) { return std::floor(t / dt + 1e-9) * dt; }

QString keyList(const std::vector<std::pair<P, double>>& edits) {
    QStringList keys;
    for (const auto& e : edits) keys << qstr(paramSpec(e.first).key);
    return keys.join(QStringLiteral(", "));
}

}  // namespace

class SimWorker::Sink : public SampleSink {
public:
    explicit Sink(SimWorker& w) : w_(w) {}
    void onSample(const Sample& s) override { w_.onSample(s); }

private:
    SimWorker& w_;
};

SimWorker::SimWorker(std::shared_ptr<EditMailbox> mailbox) : mailbox_(std::move(mailbox)) {}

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
    spool_ = std::make_unique<CsvSpool>();
    sink_ = std::make_unique<Sink>(*this);
    // a spool that cannot be created only disables the CSV export, which then says why
    try {
        params_ = params;
        sim_ = std::make_unique<Simulation>(runParams(params_));
    } catch (const std::exception& e) {
        // fall back to the defaults so the window always has a model
        params_ = Params();
        sim_ = std::make_unique<Simulation>(runParams(params_));
        emit paramsRejected({EditEffect::kNone, {QStringLiteral("*")}, params_,
                             QString::fromUtf8(e.what())});
    }
    newRun();
    emit paramsApplied({EditEffect::kRestarted, {QStringLiteral("*")}, params_, {}});
    emitStatus();
}

void SimWorker::shutdown() {
    // runs on the worker thread: the Simulation dies on the thread that created it
    if (timer_ != nullptr) timer_->stop();
    delete timer_;
    timer_ = nullptr;
    sim_.reset();
    spool_.reset();
    state_ = RunState::kPaused;
}

void SimWorker::loadParams(const Params& params) {
    if (!sim_) return;
    try {
        sim_->reset(runParams(params));
    } catch (const std::exception& e) {
        emit paramsRejected({EditEffect::kNone, {QStringLiteral("*")}, params_,
                             QString::fromUtf8(e.what())});
        return;
    }
    params_ = params;
    mailbox_->take();  // edits aimed at the old scenario are void
    if (state_ == RunState::kFailed) state_ = RunState::kPaused;
    newRun();
    emit paramsApplied({EditEffect::kRestarted, {QStringLiteral("*")}, params_, {}});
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
    rtf_ = 0;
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
        fail(QString::fromUtf8(e.what()), 0.0);
        return;
    }
    state_ = RunState::kPaused;
    updateTimer();
    newRun();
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

void SimWorker::requestKpi() { emitKpi(); }

void SimWorker::exportCsv(const QString& path) {
    if (!spool_) {
        emit csvExported(path, false, QStringLiteral("no run data"));
        return;
    }
    const QString err = spool_->copyTo(path);
    QString note;
    if (err.isEmpty() && spool_->full())
        note = QStringLiteral("the spool reached its size limit; the file ends at that point");
    emit csvExported(path, err.isEmpty(), err.isEmpty() ? note : err);
}

void SimWorker::configureKpi() {
    kpi_.configure(kpiPeriods_, kpiPeriod(params_), params_[P::dt_out]);
}

void SimWorker::newRun() {
    ++runId_;
    samples_ = 0;
    pending_ = SimBatch{};
    pending_.runId = runId_;
    reversals_.reset();
    liftOffs_.reset();
    kpi_.clear();
    configureKpi();
    if (spool_) spool_->truncate();
    targetTime_ = 0;
    rtf_ = 0;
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
            refused += QString::fromUtf8(e.what()) + QLatin1Char('\n');
        }
    }
    if (keys.isEmpty()) {
        emit paramsRejected({EditEffect::kNone, {}, params_, refused.trimmed()});
        return;
    }
    if (state_ == RunState::kFailed) {
        // the failed run cannot continue; the edit takes effect at Reset
        try {
            next.validate();
        } catch (const std::exception& e) {
            emit paramsRejected({EditEffect::kNone, keys, params_, QString::fromUtf8(e.what())});
            return;
        }
        params_ = next;
        emit paramsApplied({EditEffect::kNone, keys, params_, refused.trimmed()});
        return;
    }
    EditEffect effect = EditEffect::kNone;
    try {
        effect = sim_->setParams(runParams(next));
    } catch (const std::exception& e) {
        emit paramsRejected({EditEffect::kNone, keys, params_,
                             QStringLiteral("%1 not applied: %2")
                                 .arg(keyList(edits), QString::fromUtf8(e.what()))});
        return;
    }
    const bool periodChanged = kpiPeriod(next) != kpiPeriod(params_) ||
                               next[P::dt_out] != params_[P::dt_out];
    params_ = next;
    if (effect == EditEffect::kRestarted) {
        flushBatch();   // samples of the old run go out under the old runId
        newRun();
        targetTime_ = 0;
    } else if (periodChanged) {
        configureKpi();
    }
    flushSoon_ = true;  // the first samples with the edit go out at the next tick
    emit paramsApplied({effect, keys, params_, refused.trimmed()});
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
    if (after - rtfWallNs_ >= kRtfPeriodNs) {
        rtf_ = (sim_->time() - rtfSimTime_) / (static_cast<double>(after - rtfWallNs_) * 1e-9);
        rtfWallNs_ = after;
        rtfSimTime_ = sim_->time();
    }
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
        fail(QString::fromUtf8(e.what()), e.time());
    } catch (const std::exception& e) {
        fail(QString::fromUtf8(e.what()), sim_->time());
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
    if (spool_) spool_->write(s);
    ++samples_;
    pending_.samples.push_back(toPlotSample(s));
    if (auto m = reversals_.feed(s.t, s.s.stroke)) pending_.markers.push_back(*m);
    if (auto m = liftOffs_.feed(s.t, s.s.bitLoad)) pending_.markers.push_back(*m);
    kpi_.push(std::lround(s.t / params_[P::dt_out]), toMetricSample(s.s));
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
    if (pending_.samples.empty() && pending_.markers.empty()) return;
    if (pending_.samples.size() > kMaxPendingSamples) {
        const auto drop = static_cast<std::ptrdiff_t>(pending_.samples.size() - kMaxPendingSamples);
        const double tFirst = pending_.samples[static_cast<std::size_t>(drop)].t;
        pending_.samples.erase(pending_.samples.begin(), pending_.samples.begin() + drop);
        std::erase_if(pending_.markers, [tFirst](const Marker& m) { return m.t < tFirst; });
    }
    SimBatch out;
    out.runId = runId_;
    out.samples.reserve(pending_.samples.size());
    std::swap(out.samples, pending_.samples);
    std::swap(out.markers, pending_.markers);
    emit batchReady(out);
}

void SimWorker::emitStatus() {
    lastStatusNs_ = wall_.nsecsElapsed();
    RunStatus st;
    st.state = state_;
    st.runId = runId_;
    st.simTime = sim_ ? std::max(0.0, sim_->time()) : 0.0;
    st.realTimeFactor = state_ == RunState::kRunning ? rtf_ : 0.0;
    st.speed = speed_;
    st.stopTime = stopTime_;
    st.samples = samples_;
    st.spoolFull = spool_ && spool_->full();
    st.warnings = warnings_;
    warnings_ = 0;
    if (sim_) st.stats = sim_->stats();
    emit statusChanged(st);
}

void SimWorker::emitKpi() {
    lastKpiNs_ = wall_.nsecsElapsed();
    if (!sim_) return;
    kpiDirty_ = false;
    emit kpiReady(kpi_.compute(runId_, params_[P::f_hf], params_.flag(P::sub_on)));
}

}  // namespace heavelab::ui
