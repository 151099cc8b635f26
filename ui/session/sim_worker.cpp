#include "ui/session/sim_worker.h"

#include <QDir>
#include <QFile>
#include <QThreadPool>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

#include "model/physics/feedforward.h"
#include "model/run/lanes.h"
#include "model/physics/model_setup.h"
#include "model/physics/signal_table.h"
#include "model/training/wob_setpoint.h"
#include "model/analysis/plausibility.h"
#include "ui/session/console_feed.h"
#include "model/run/events.h"
#include "ui/session/edit_mailbox.h"
#include "ui/session/messages.h"
#include "ui/session/run_record.h"
#include "ui/session/sim_controller.h"

namespace heavelab::ui {
namespace {

constexpr qint64 kBatchPeriodNs = 25'000'000;   // extents to the UI at ~40 Hz
constexpr qint64 kStatusPeriodNs = 100'000'000;
constexpr qint64 kKpiPeriodNs = 500'000'000;
constexpr qint64 kConsolePeriodNs = 100'000'000;  // the driller's console at ~10 Hz
constexpr qint64 kRtfPeriodNs = 500'000'000;
constexpr qint64 kFirstRtfPeriodNs = 100'000'000;  // right after a (re)start: a first figure soon
constexpr double kMaxChunk = 0.5;               // s of simulated time per advanceTo call
constexpr double kMaxWallStep = 0.1;            // after a stall, do not try to catch up

// The output grid point at or below t (the model emits samples t_k = k dt_out <= t).
double gridFloor(double t, double dt) { return std::floor(t / dt + 1e-9) * dt; }

ParamsReport report(int lane, EditEffect effect, QStringList keys, const Params& p, QString message,
                    double t, const Params* base = nullptr) {
    ParamsReport r;
    r.lane = lane;
    r.effect = effect;
    r.keys = std::move(keys);
    r.params = p;
    r.message = std::move(message);
    r.t = t;
    r.base = base != nullptr ? *base : p;
    return r;
}

// "active_on=0, F1=3000": the keys an event or edit set, for the event log
QString keyValues(const std::vector<std::pair<P, double>>& set) {
    QStringList parts;
    for (const auto& [id, v] : set) parts << QStringLiteral("%1=%2").arg(qstr(paramSpec(id).key), qstr(formatValue(v)));
    return parts.join(QStringLiteral(", "));
}

QString eventLabel(const ScenarioEvent& e) {
    return e.label.empty() ? keyValues(e.set) : QString::fromStdString(e.label);
}

const QStringList kAll{QStringLiteral("*")};

// A WOB-setpoint change of the console: the drill line (y_ref_offset) trimmed so that the static
// bit load becomes `setpoint` (N), the model's rule (wob_setpoint.h; W_bit itself re-balances).
std::vector<std::pair<P, double>> wobSetpointEdit(const Params& p, double setpoint) {
    return {{P::y_ref_offset, trimForWob(p, buildModelConstants(p), setpoint)}};
}

}  // namespace

class SimWorker::Sink : public SampleSink {
public:
    Sink(SimWorker& w, Lane& lane) : w_(w), lane_(lane) {}
    void onSample(const Sample& s) override { w_.onSample(lane_, s); }
    void onScheduledEvent(const ScenarioEvent& e, double t) override {
        w_.onScheduledEvent(lane_, e, t);
        w_.onEventApplied(lane_, e, t);  // the console and the session log
    }

private:
    SimWorker& w_;
    Lane& lane_;
};

struct SimWorker::Lane {
    int index = 0;
    Params params;  // user-facing (scenario t_end kept), the exercise's events included
    Params base;    // start + live edits, without events: what Reset restarts from
    std::unique_ptr<Simulation> sim;
    std::unique_ptr<Sink> sink;
    std::unique_ptr<RecordWriter> record;
    RunRecipe recipe;
    SimBatch pending;
    StrokeReversalDetector reversals;
    LiftOffDetector liftOffs;
    KpiWindow kpi;
    ScenarioKpiWindow scenarioKpi;
    long samples = 0;
    std::vector<Marker> history;  // every marker of this run (re-sent after a backtrack)
};

// What a lane needs to continue exactly from a snapshot: the model's state, and the worker's
// bookkeeping of the run so far (the record itself is copied from the files at backtrack).
struct SimWorker::LaneSnapshot {
    SimulationSnapshot sim;
    Params params, base;
    RunRecipe recipe;
    StrokeReversalDetector reversals;
    LiftOffDetector liftOffs;
    KpiWindow kpi;
    ScenarioKpiWindow scenarioKpi;
    long samples = 0;
    std::size_t markers = 0;  // history size
};

struct SimWorker::Snapshot {
    SnapshotInfo info;
    std::vector<ScenarioEvent> events;  // the timeline in force when it was taken
    std::vector<LaneSnapshot> lanes;
};

SimWorker::Lane& SimWorker::a() { return *lanes_.front(); }
Simulation& SimWorker::simA() { return *lanes_.front()->sim; }

SimWorker::SimWorker(std::shared_ptr<EditMailbox> mailbox, QString recordDir, SimController* ui)
    : mailbox_(std::move(mailbox)), recordDir_(std::move(recordDir)), ui_(ui) {}

SimWorker::~SimWorker() = default;

QString SimWorker::laneRecordDir(const QString& recordDir, int lane) {
    return recordDir + QLatin1Char('/') + laneName(lane);
}

Params SimWorker::runParams(const Params& p) const {
    Params r = p;
    r.setRaw(P::t_end, kOpenEndTime);
    return r;
}

std::unique_ptr<SimWorker::Lane> SimWorker::makeLane(int index, const Params& params) {
    auto lane = std::make_unique<Lane>();
    lane->index = index;
    lane->params = index == 0 ? params : onTheSeaOf(params, a().base);
    lane->base = lane->params;
    lane->sim = std::make_unique<Simulation>(runParams(lane->params));  // throws on bad input
    if (!events_.empty()) lane->sim->setEventSchedule(EventSchedule(events_));
    lane->sink = std::make_unique<Sink>(*this, *lane);
    const QString dir = laneRecordDir(recordDir_, index);
    QDir().mkpath(dir);
    lane->record = std::make_unique<RecordWriter>(dir);
    return lane;
}

void SimWorker::initialize(const Params& params) {
    wall_.start();
    timer_ = new QTimer(this);
    connect(timer_, &QTimer::timeout, this, &SimWorker::tick);
    try {
        lanes_.push_back(makeLane(0, params));
    } catch (const std::exception& e) {
        // fall back to the defaults so the window always has a model
        lanes_.clear();
        lanes_.push_back(makeLane(0, Params()));
        toUi(&SimController::deliverParamsRejected, report(0, EditEffect::kNone, kAll, a().params, shortMessage(e.what()), 0));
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
        toUi(&SimController::deliverParamsApplied, report(l->index, EditEffect::kRestarted, kAll, l->params, {}, 0, &l->base));
}

void SimWorker::restartAll() {
    if (state_ == RunState::kFailed) state_ = RunState::kPaused;
    mailbox_->take();  // edits aimed at the old lanes are void
    newRun();
    if (state_ == RunState::kRunning) start();  // re-arms the paced clock at t = 0
}

void SimWorker::loadParams(int lane, const Params& params) { loadScenario(lane, params, events_); }

void SimWorker::loadScenario(int lane, const Params& params, std::vector<ScenarioEvent> events) {
    if (!ready() || lane < 0 || lane >= static_cast<int>(lanes_.size())) return;
    try {
        const Params p = lane == 0 ? params : onTheSeaOf(params, a().base);
        if (lane == 0) {
            validateEvents(p, events);  // throws "event N (t = ...): ..." before touching the run
            for (std::size_t i = 1; i < lanes_.size(); ++i) validateEvents(onTheSeaOf(lanes_[i]->base, p), events);
        }
        lanes_[static_cast<std::size_t>(lane)]->sim->reset(runParams(p));
        lanes_[static_cast<std::size_t>(lane)]->params = p;
        lanes_[static_cast<std::size_t>(lane)]->base = p;
        if (lane == 0) {
            // the new sea applies to every lane
            for (std::size_t i = 1; i < lanes_.size(); ++i) {
                Lane& l = *lanes_[i];
                l.base = l.params = onTheSeaOf(l.base, p);
                l.sim->reset(runParams(l.params));
            }
            events_ = EventSchedule(std::move(events)).events();  // sorted (stable)
            for (const auto& l : lanes_) l->sim->setEventSchedule(EventSchedule(events_));
        }
    } catch (const std::exception& e) {
        toUi(&SimController::deliverParamsRejected, report(lane, EditEffect::kNone, kAll,
                                   lanes_[static_cast<std::size_t>(lane)]->params, shortMessage(e.what()), 0));
        return;
    }
    restartAll();
    reportAll();
    emitStatus();
}

void SimWorker::addLane(const Params& params) {
    if (!ready() || lanes_.size() >= static_cast<std::size_t>(kMaxLanes)) return;
    try {
        lanes_.push_back(makeLane(static_cast<int>(lanes_.size()), params));
    } catch (const std::exception& e) {
        toUi(&SimController::deliverParamsRejected, report(static_cast<int>(lanes_.size()), EditEffect::kNone, kAll, params,
                                   QStringLiteral("lane %1 not added: %2")
                                       .arg(laneName(static_cast<int>(lanes_.size())), shortMessage(e.what())),
                                   0));
        return;
    }
    for (const auto& l : lanes_) l->sim->reset(runParams(l->params));
    restartAll();
    toUi(&SimController::deliverParamsApplied, report(-1, EditEffect::kRestarted, kAll, a().params, {}, 0));
    reportAll();
    emitStatus();
}

void SimWorker::removeLane(int lane) {
    if (lane <= 0 || lane >= static_cast<int>(lanes_.size())) return;
    lanes_.erase(lanes_.begin() + lane);
    // the remaining lanes keep their letters in order (C becomes B): renumber and re-home records
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        Lane& l = *lanes_[i];
        if (l.index == static_cast<int>(i)) continue;
        l.index = static_cast<int>(i);
        l.record = std::make_unique<RecordWriter>(laneRecordDir(recordDir_, l.index));
    }
    for (const auto& l : lanes_) l->sim->reset(runParams(l->params));
    restartAll();
    toUi(&SimController::deliverParamsApplied, report(-1, EditEffect::kRestarted, kAll, a().params, {}, 0));
    reportAll();
    emitStatus();
}

void SimWorker::start() {
    if (!ready()) return;
    if (state_ == RunState::kFailed) {
        toUi(&SimController::deliverRunFailed, QStringLiteral("The run failed at t = %1 s; press Reset to start again.")
                           .arg(simA().time(), 0, 'f', 3),
                       simA().time());
        return;
    }
    if (simA().time() >= stopTime_ - 0.5 * a().params[P::dt_out]) stopTime_ = kNoStopTime;
    state_ = RunState::kRunning;
    targetTime_ = simA().time();
    lastTickNs_ = wall_.nsecsElapsed();
    rtfWallNs_ = lastTickNs_;
    rtfSimTime_ = simA().time();
    updateTimer();
    emitStatus();
}

void SimWorker::pause() {
    if (state_ == RunState::kRunning) state_ = RunState::kPaused;
    updateTimer();
    flushBatch();
    emitStatus();
    emitKpi();
    emitConsole(false);
}

void SimWorker::step() {
    if (!ready() || state_ == RunState::kFailed) return;
    if (state_ == RunState::kRunning) pause();
    drainEdits();
    const double dt = a().params[P::dt_out];
    const double target = gridFloor(std::min(simA().time() + std::max(kStepSeconds, dt), stopTime_), dt);
    advanceUntil(target, wall_.nsecsElapsed() + 1'000'000'000);
    flushBatch();
    emitStatus();
    emitKpi();
    emitConsole(false);
}

void SimWorker::reset() {
    if (!ready()) return;
    drainEdits();
    try {
        // the exercise starts over: events and faults triggered now are undone, edits kept
        for (const auto& l : lanes_) {
            l->sim->reset(runParams(l->base));
            l->params = l->base;
        }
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
    speed_ = speed > 0 ? speed : 1.0;
    targetTime_ = ready() ? simA().time() : 0.0;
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
    if (!ready()) {
        toUi(&SimController::deliverCsvExported, path, false, QStringLiteral("no run data"));
        return;
    }
    std::vector<LaneRecipe> recipes;
    for (const auto& l : lanes_) recipes.push_back({lanes_.size() > 1 ? laneName(l->index) : QString(), l->recipe});
    const long rows = simA().sampleIndex() + 1;
    QThreadPool::globalInstance()->start([this, recipes, rows, path, cancel] {
        // a pool thread: emits only (queued to the controller), touches no member
        const QString err = writeLanesCsv(
            recipes, rows, path, [this](long done, long total) { toUi(&SimController::deliverCsvProgress, done, total); },
            *cancel);
        toUi(&SimController::deliverCsvExported, path, err.isEmpty(), err);
    });
}

void SimWorker::configureKpi() {
    for (const auto& l : lanes_) l->kpi.configure(kpiPeriods_, kpiPeriod(l->params), l->params[P::dt_out]);
}

void SimWorker::newRun() {
    ++runId_;
    // the trainee's actions belonged to the old run: lane A's schedule is the exercise's again
    // (the sim is at t = 0, before its first sample: setting it re-initialises nothing)
    if (ready() && !traineeEvents_.empty() && simA().sampleIndex() < 0) simA().setEventSchedule(EventSchedule(events_));
    traineeEvents_.clear();
    actions_.clear();
    edits_.clear();
    for (const auto& lp : lanes_) {
        Lane& l = *lp;
        l.samples = 0;
        l.pending = SimBatch{};
        l.pending.runId = runId_;
        l.pending.lane = l.index;
        l.pending.dt = l.params[P::dt_out];
        l.reversals.reset();
        l.liftOffs.reset();
        l.kpi.clear();
        l.scenarioKpi.configure(l.params);
        l.record->begin(runId_);
        l.recipe = RunRecipe{runParams(l.params), {}, events_};
        l.history.clear();
    }
    snapshots_.clear();  // a snapshot belongs to the run it was taken in
    emitSnapshots();
    consoleSnapshots_.clear();
    restartConsole();
    configureKpi();
    targetTime_ = 0;
    rtfWallNs_ = wall_.nsecsElapsed();
    rtfSimTime_ = 0;
    // emit the t = 0 samples at once so the charts show the new equilibria
    advanceTo(0.0);
    flushBatch();
    emitKpi();
}

void SimWorker::drainEdits() {
    if (!ready()) return;
    const auto edits = mailbox_->take();
    if (edits.empty()) return;

    // the sea is lane A's: a sea key edited on any lane applies to every lane
    std::vector<Params> next, nextBase;  // base: the same edits without the events
    for (const auto& l : lanes_) {
        next.push_back(l->params);
        nextBase.push_back(l->base);
    }
    std::vector<QStringList> keys(lanes_.size());
    std::vector<std::vector<std::pair<P, double>>> sets(lanes_.size());
    QString refused;
    for (const ParamEdit& e : edits) {
        if (e.lane < 0 || e.lane >= static_cast<int>(lanes_.size())) continue;
        const bool shared = sharedWithLaneA(paramSpec(e.id));
        try {
            for (std::size_t i = 0; i < lanes_.size(); ++i) {
                if (!shared && static_cast<int>(i) != e.lane) continue;
                next[i].set(e.id, e.value);
                nextBase[i].set(e.id, e.value);
                keys[i] << qstr(paramSpec(e.id).key);
                sets[i].emplace_back(e.id, e.value);
            }
        } catch (const std::exception& ex) {
            refused += shortMessage(ex.what()) + QLatin1Char('\n');
        }
    }
    const double t = std::max(0.0, simA().time());
    bool any = false;
    for (const QStringList& k : keys) any = any || !k.isEmpty();
    if (!any) {
        toUi(&SimController::deliverParamsRejected, report(edits.front().lane, EditEffect::kNone, {},
                                   lanes_[static_cast<std::size_t>(std::clamp(edits.front().lane, 0, static_cast<int>(lanes_.size()) - 1))]->params,
                                   refused.trimmed(), t));
        return;
    }
    if (state_ == RunState::kFailed) {
        // a failed run cannot continue; the edits take effect at Reset
        for (std::size_t i = 0; i < lanes_.size(); ++i) {
            if (keys[i].isEmpty()) continue;
            try {
                next[i].validate();
            } catch (const std::exception& ex) {
                toUi(&SimController::deliverParamsRejected, report(static_cast<int>(i), EditEffect::kNone, keys[i], lanes_[i]->params,
                                           shortMessage(ex.what()), t));
                continue;
            }
            lanes_[i]->params = next[i];
            lanes_[i]->base = nextBase[i];
            toUi(&SimController::deliverParamsApplied, report(static_cast<int>(i), EditEffect::kNone, keys[i], next[i], refused.trimmed(), t, &nextBase[i]));
        }
        return;
    }
    // apply lane by lane; any restart restarts every lane (lockstep on the same sea)
    std::vector<EditEffect> effects(lanes_.size(), EditEffect::kNone);
    bool restart = false;
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        if (keys[i].isEmpty()) continue;
        Lane& l = *lanes_[i];
        try {
            effects[i] = l.sim->setParams(runParams(next[i]));
        } catch (const std::exception& ex) {
            toUi(&SimController::deliverParamsRejected, report(static_cast<int>(i), EditEffect::kNone, keys[i], l.params,
                                       QStringLiteral("%1 not applied: %2")
                                           .arg(keys[i].join(QStringLiteral(", ")), shortMessage(ex.what())),
                                       t));
            keys[i].clear();
            continue;
        }
        l.params = next[i];
        l.base = nextBase[i];
        restart = restart || effects[i] == EditEffect::kRestarted;
    }
    if (restart) {
        flushBatch();  // the old run's last extents go out under the old runId
        // from t = 0 again: the start parameters with the edits, the events to come
        for (const auto& l : lanes_) {
            l->params = l->base;
            l->sim->reset(runParams(l->params));
        }
        newRun();
    } else {
        configureKpi();
        for (std::size_t i = 0; i < lanes_.size(); ++i) {
            if (keys[i].isEmpty()) continue;
            Lane& l = *lanes_[i];
            l.recipe.edits.push_back({l.sim->sampleIndex(), runParams(l.params)});
            if (l.index == 0) {
                SessionEdit se{t, {}};
                for (const QString& k : keys[i]) se.keys.push_back(k.toStdString());
                edits_.push_back(std::move(se));
            }
            const QString what = (lanes_.size() > 1 ? laneName(l.index) + QStringLiteral(": ") : QString()) +
                                 keys[i].join(QStringLiteral(", "));
            const Marker m{t, 0.0, MarkerKind::kEdit, what, keyValues(sets[i])};
            l.pending.markers.push_back(m);
            l.history.push_back(m);
        }
    }
    flushSoon_ = true;  // the first samples with the edit go out at the next tick
    if (state_ != RunState::kRunning) flushBatch();  // paused: its marker now (no tick comes)
    for (std::size_t i = 0; i < lanes_.size(); ++i)
        if (!keys[i].isEmpty())
            toUi(&SimController::deliverParamsApplied, report(static_cast<int>(i), restart ? EditEffect::kRestarted : effects[i], keys[i],
                                      lanes_[i]->params, refused.trimmed(), restart ? 0.0 : t, &lanes_[i]->base));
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
    const qint64 period = simA().time() - rtfSimTime_ < 1.0 && rtf_ == 0 ? kFirstRtfPeriodNs : kRtfPeriodNs;
    if (now - rtfWallNs_ < period) return;
    const double ds = simA().time() - rtfSimTime_;
    if (ds > 0) rtf_ = ds / (static_cast<double>(now - rtfWallNs_) * 1e-9);
    rtfWallNs_ = now;
    rtfSimTime_ = simA().time();
}

void SimWorker::tick() {
    drainEdits();
    if (state_ != RunState::kRunning || !ready()) return;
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
    const bool behind = target - simA().time() > a().params[P::dt_out];
    targetTime_ = (fastest || behind) ? simA().time() : target;

    const qint64 after = wall_.nsecsElapsed();
    measureRtf(after);
    if (simA().time() >= stopTime_ - 0.5 * a().params[P::dt_out]) {
        state_ = RunState::kPaused;
        updateTimer();
        flushBatch();
        emitStatus();
        emitKpi();
        emitConsole(true);
        toUi(&SimController::deliverStopTimeReached, simA().time());
        return;
    }
    if (flushSoon_ || after - lastBatchNs_ >= kBatchPeriodNs) flushBatch();
    flushSoon_ = false;
    if (after - lastStatusNs_ >= kStatusPeriodNs) emitStatus();
    if (kpiDirty_ && after - lastKpiNs_ >= kKpiPeriodNs) emitKpi();
    if (after - lastConsoleNs_ >= kConsolePeriodNs) emitConsole(false);
}

bool SimWorker::advanceTo(double t) {
    // lockstep: every lane to the same output time
    for (const auto& l : lanes_) {
        try {
            l->sim->advanceTo(t, *l->sink);
        } catch (const SimulationError& e) {
            fail(QStringLiteral("%1%2").arg(lanes_.size() > 1 ? QStringLiteral("lane %1: ").arg(laneName(l->index)) : QString(),
                                            shortMessage(e.what())),
                 e.time());
            return false;
        } catch (const std::exception& e) {
            fail(shortMessage(e.what()), l->sim->time());
            return false;
        }
    }
    return true;
}

bool SimWorker::advanceUntil(double target, qint64 deadlineNs) {
    const double dt = a().params[P::dt_out];
    for (;;) {
        const double t = simA().time();
        if (simA().sampleIndex() >= 0 && t >= target - 0.5 * dt) return true;
        // a chunk always covers at least one output interval, or a coarse dt_out would stall
        double next = std::min(target, t + std::max(kMaxChunk, dt));
        next = std::max(gridFloor(next, dt), 0.0);
        if (simA().sampleIndex() >= 0 && next <= t) return true;
        if (next > kOpenEndTime) {
            fail(QStringLiteral("reached the end of the open-ended run"), t);
            return false;
        }
        if (!advanceTo(next)) return false;
        if (wall_.nsecsElapsed() >= deadlineNs) return true;
    }
}

void SimWorker::onSample(Lane& l, const Sample& s) {
    l.record->append(s);
    const long k = l.samples++;
    if (k == 0)
        for (std::size_t i = 0; i < kSignalCount; ++i)
            l.pending.staticRow[i] = static_cast<float>(signalTable()[i].read(s));
    if (auto m = l.reversals.feed(s.t, s.s.stroke)) {
        l.pending.markers.push_back(*m);
        l.history.push_back(*m);
    }
    if (auto m = l.liftOffs.feed(s.t, s.s.bitLoad)) {
        l.pending.markers.push_back(*m);
        l.history.push_back(*m);
    }
    const MetricSample ms = toMetricSample(s.s);
    l.kpi.push(k, ms);
    l.scenarioKpi.push(k, ms);
    warnings_ |= checkPlausibility(l.sim->constants(), s.s);
    kpiDirty_ = true;
    if (l.index == 0 && k == 0) firstSampleA_ = s;
    if (l.index == 0 && console_) console_->onSample(s);
}

void SimWorker::fail(const QString& what, double t) {
    flushBatch();  // the last good data stays on screen
    state_ = RunState::kFailed;
    updateTimer();
    emitStatus();
    toUi(&SimController::deliverRunFailed, what, t);
}

void SimWorker::flushBatch() {
    lastBatchNs_ = wall_.nsecsElapsed();
    for (const auto& lp : lanes_) {
        Lane& l = *lp;
        l.record->flush();
        if (l.record->writtenRows() == l.pending.rows && l.pending.markers.empty()) continue;
        l.pending.firstRow = l.record->firstRow();
        l.pending.rows = l.record->writtenRows();
        toUi(&SimController::deliverBatchReady, l.pending);
        l.pending.markers.clear();
    }
}

void SimWorker::emitStatus() {
    lastStatusNs_ = wall_.nsecsElapsed();
    RunStatus st;
    st.state = state_;
    st.lanes = static_cast<int>(lanes_.size());
    st.runId = runId_;
    st.simTime = ready() ? std::max(0.0, simA().time()) : 0.0;
    st.realTimeFactor = rtf_;
    st.speed = speed_;
    st.stopTime = stopTime_;
    st.samples = ready() ? a().samples : 0;
    for (const auto& l : lanes_) {
        st.recordBytes += l->record->bytesOnDisk();
        st.recordTrimmed = st.recordTrimmed || l->record->firstRow() > 0;
        if (st.recordError.isEmpty()) st.recordError = l->record->error();
    }
    st.warnings = warnings_;
    warnings_ = 0;
    if (ready()) st.stats = simA().stats();
    toUi(&SimController::deliverStatusChanged, st);
}

void SimWorker::emitKpi() {
    lastKpiNs_ = wall_.nsecsElapsed();
    kpiDirty_ = false;
    for (const auto& l : lanes_) {
        const double fHf = l->params[P::f_hf];
        const bool sub = l->params.flag(P::sub_on);
        KpiResult r = kpiMode_ == KpiMode::kScenarioWindow ? l->scenarioKpi.compute(runId_, fHf, sub)
                                                           : l->kpi.compute(runId_, fHf, sub);
        r.lane = l->index;
        toUi(&SimController::deliverKpiReady, r);
    }
}

// ---- the driller's console

void SimWorker::restartConsole() {
    if (!ready()) return;
    Scenario sc = consoleScenario_;
    sc.params = a().params;  // what lane A runs with; the scenario's t_end (the scorer's window)
    // the run's events (a "fault" given as an index refers to them); the feed hears of each
    // event when the run applies it
    sc.events = simA().eventSchedule().events();
    try {
        console_ = std::make_unique<ConsoleFeed>(sc);
    } catch (const std::exception&) {
        console_.reset();  // a bad scoring section: no console figures for this run
    }
    lastConsoleNs_ = 0;
}

void SimWorker::setConsoleScenario(const Scenario& scenario) {
    consoleScenario_ = scenario;
    // otherwise from the next run (a scenario load restarts the run right after this)
    if (ready() && simA().sampleIndex() <= 0) {
        restartConsole();
        if (simA().sampleIndex() == 0) console_->onSample(firstSampleA_);
    }
}

void SimWorker::emitConsole(bool final) {
    lastConsoleNs_ = wall_.nsecsElapsed();
    if (!console_ || !ready()) return;
    toUi(&SimController::deliverConsoleReady, console_->report(runId_, final));
}

void SimWorker::onEventApplied(Lane& l, const ScenarioEvent& e, double t) {
    // after onScheduledEvent has mirrored the parameters and marked the charts
    if (l.index != 0) return;
    if (console_) console_->onEvent(e, t, l.params);
    const auto it = std::find(traineeEvents_.begin(), traineeEvents_.end(), e);
    if (it != traineeEvents_.end())
        for (const auto& [id, v] : e.set) actions_.push_back({t, std::string(paramSpec(id).key), v, e.label});
}

void SimWorker::applyConsoleAction(const ConsoleAction& action) {
    drainEdits();  // edits posted before the action apply first
    if (!ready() || state_ == RunState::kFailed) return;
    Lane& l = a();
    // the parameters once the trainee's pending actions have applied
    Params now = l.params;
    for (const ScenarioEvent& e : traineeEvents_)
        if (e.t > simA().time()) now = applyEvent(now, e);
    ScenarioEvent e;
    e.t = simA().nextQuietEventTime();
    e.by = EventSource::kTrainee;  // the scorer's reactions count trainee events
    try {
        switch (action.kind) {
            case ConsoleActionKind::kSetWobSetpoint:
                e.set = wobSetpointEdit(now, action.value);
                e.label = "trainee: WOB setpoint " + formatValue(std::round(action.value * 10e-3) / 10.0) + " kN";
                break;
            case ConsoleActionKind::kSetActive:
                e.set = {{P::active_on, action.value != 0.0 ? 1.0 : 0.0}};
                e.label = action.value != 0.0 ? "trainee: active compensation on" : "trainee: active compensation off";
                break;
            case ConsoleActionKind::kRetune: {
                // the parameter panel's Retune: the model's design rule for the present delay and sea
                const FeedForwardGains g = designFeedForward(now);
                e.set = {{P::ks2, g.ks2}, {P::ks3, g.ks3}};
                e.label = "trainee: retune feed-forward";
                break;
            }
        }
        Params next = applyEvent(now, e);
        next.validate();
        if (editRestartsRun(runParams(now), buildModelConstants(runParams(now)), runParams(next),
                            buildModelConstants(runParams(next))))
            throw std::invalid_argument("it would move the static balance");
        simA().addEvent(e);
    } catch (const std::exception& ex) {
        toUi(&SimController::deliverParamsRejected,
             report(0, EditEffect::kNone, {}, l.params,
                    QStringLiteral("%1 refused: %2").arg(QString::fromStdString(e.label), shortMessage(ex.what())),
                    simA().time()));
        return;
    }
    traineeEvents_.push_back(e);
    // the recipe's schedule (the start one, or the last re-schedule's) gains the event: added
    // quietly, it is as if it had been there all along
    RecipeEdit* last = nullptr;
    for (RecipeEdit& re : l.recipe.edits)
        if (re.reschedule) last = &re;
    (last != nullptr ? last->events : l.recipe.events) = simA().eventSchedule().events();
    if (state_ != RunState::kRunning) {
        // paused: show the action at once (one sample step takes it to its time)
        advanceUntil(e.t, wall_.nsecsElapsed() + 200'000'000);
        flushBatch();
        emitStatus();
        emitConsole(false);
    }
}

void SimWorker::saveSession(const QString& path, const Scenario& meta) {
    if (!ready() || a().samples < 2) {
        toUi(&SimController::deliverSessionSaved, path, false, QStringLiteral("nothing recorded yet: run the exercise first"));
        return;
    }
    const Lane& l = a();
    const double dt = l.params[P::dt_out];
    const long rows = l.samples;
    const double tLast = static_cast<double>(rows - 1) * dt;
    auto data = std::make_shared<SessionData>();
    data->scenario = meta;
    data->scenario.scoring = consoleScenario_.scoring;
    data->scenario.params = l.recipe.initial;
    data->scenario.params.setRaw(P::t_end, tLast);
    data->scenario.events.clear();
    for (const ScenarioEvent& e : l.recipe.events) {
        if (e.t > tLast) continue;  // not reached: not part of this session
        data->scenario.events.push_back(e);
        const bool mine = std::find(traineeEvents_.begin(), traineeEvents_.end(), e) != traineeEvents_.end();
        data->eventSources.push_back(mine || e.by == EventSource::kTrainee ? "trainee" : "scenario");
    }
    data->actions = actions_;
    // everything applied between samples rather than as an event: the parameter panel's edits
    // (keys known), an instructor's "trigger now", a timeline re-schedule, a snapshot (CVODE
    // re-initialised). Any of them makes the re-run from the events close, not exact.
    std::vector<bool> used(edits_.size(), false);
    for (const RecipeEdit& re : l.recipe.edits) {
        SessionEdit se{static_cast<double>(re.k) * dt, {}};
        for (std::size_t i = 0; i < edits_.size() && se.keys.empty(); ++i)
            if (!used[i] && std::abs(edits_[i].t - se.t) < 0.5 * dt && !re.reschedule && !re.snapshot) {
                used[i] = true;
                se.keys = edits_[i].keys;
            }
        if (se.keys.empty())
            se.keys = {re.reschedule ? "(timeline re-scheduled)" : re.snapshot ? "(snapshot)" : "(instructor: triggered now)"};
        data->edits.push_back(std::move(se));
    }
    data->scoreJson = console_ ? console_->scoreJson() : std::string();
    data->dt = dt;
    data->rows = rows;
    const RunRecipe recipe = l.recipe;
    QThreadPool::globalInstance()->start([this, data, recipe, rows, path] {
        // a pool thread: emits only (queued to the controller), touches no member
        struct Rows : SampleSink {
            std::vector<double>& out;
            explicit Rows(std::vector<double>& o) : out(o) {}
            void onSample(const Sample& s) override {
                for (const SignalSpec& sp : signalTable()) out.push_back(sp.read(s));
            }
        } sink(data->samples);
        data->samples.reserve(static_cast<std::size_t>(rows) * kSignalCount);
        const std::atomic<bool> never{false};
        QString err = replayRecipe(recipe, rows, sink, never);
        if (err.isEmpty() && data->samples.size() != static_cast<std::size_t>(rows) * kSignalCount)
            err = QStringLiteral("the run could not be recomputed to its last sample");
        if (err.isEmpty()) {
            try {
                saveSessionFile(*data, std::filesystem::path(QFile::encodeName(path).toStdString()));
            } catch (const std::exception& e) {
                err = shortMessage(e.what());
            }
        }
        toUi(&SimController::deliverSessionSaved, path, err.isEmpty(), err);
    });
}

// ---- the exercise: events, faults triggered now, snapshots (issue 10)

void SimWorker::onScheduledEvent(Lane& l, const ScenarioEvent& e, double t) {
    // the model applied the event's keys (Simulation params); mirror them, t_end stays the user's
    Params p = l.sim->params();
    p.setRaw(P::t_end, l.params[P::t_end]);
    l.params = p;
    const Marker m{t, 0.0, MarkerKind::kEvent, eventLabel(e), keyValues(e.set)};
    l.pending.markers.push_back(m);
    l.history.push_back(m);
    flushSoon_ = true;
    QStringList keys;
    for (const auto& kv : e.set) keys << qstr(paramSpec(kv.first).key);
    toUi(&SimController::deliverParamsApplied, report(l.index, EditEffect::kContinued, keys, l.params, {}, t, &l.base));
    if (l.index == 0) configureKpi();  // a sea-state event changes the KPI period
}

void SimWorker::setEvents(std::vector<ScenarioEvent> events) {
    if (!ready()) return;
    events = EventSchedule(std::move(events)).events();
    try {
        for (const auto& l : lanes_) validateEvents(l->base, events);
    } catch (const std::exception& e) {
        toUi(&SimController::deliverParamsRejected,
             report(0, EditEffect::kNone, {QStringLiteral("events")}, a().params,
                    QStringLiteral("timeline not applied: %1").arg(shortMessage(e.what())), simA().time(), &a().base));
        return;
    }
    events_ = std::move(events);
    for (const auto& l : lanes_) {
        const bool started = l->sim->sampleIndex() >= 0;
        l->sim->setEventSchedule(EventSchedule(events_));  // past events stay past
        if (!started) {
            l->recipe.events = events_;
        } else {
            RecipeEdit re{l->sim->sampleIndex(), runParams(l->params)};
            re.reschedule = true;
            re.events = events_;
            l->recipe.edits.push_back(std::move(re));
        }
    }
}

void SimWorker::triggerNow(const ScenarioEvent& ev) {
    if (!ready() || state_ == RunState::kFailed) return;
    const double t = std::max(0.0, simA().time());
    ScenarioEvent e = ev;
    e.t = t;
    std::vector<Params> next;
    try {
        for (const auto& l : lanes_) {
            validateEvents(runParams(l->params), {e});  // keys that continue the run only
            next.push_back(applyEvent(l->params, e));
        }
    } catch (const std::exception& ex) {
        toUi(&SimController::deliverParamsRejected,
             report(0, EditEffect::kNone, {}, a().params, QStringLiteral("%1 not triggered: %2").arg(eventLabel(e), shortMessage(ex.what())), t, &a().base));
        return;
    }
    QStringList keys;
    for (const auto& kv : e.set) keys << qstr(paramSpec(kv.first).key);
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        Lane& l = *lanes_[i];
        try {
            l.sim->setParams(runParams(next[i]));  // continues (validated above)
        } catch (const std::exception& ex) {
            fail(shortMessage(ex.what()), t);
            return;
        }
        l.params = next[i];
        l.recipe.edits.push_back({l.sim->sampleIndex(), runParams(l.params)});
        const Marker m{t, 0.0, MarkerKind::kEvent, eventLabel(e), keyValues(e.set)};
        l.pending.markers.push_back(m);
        l.history.push_back(m);
        toUi(&SimController::deliverParamsApplied, report(l.index, EditEffect::kContinued, keys, l.params, {}, t, &l.base));
    }
    configureKpi();
    flushSoon_ = true;
    if (state_ != RunState::kRunning) flushBatch();
    emitStatus();
}

void SimWorker::takeSnapshot(const QString& name) {
    if (!ready() || state_ == RunState::kFailed) return;
    flushBatch();  // the record holds every sample up to now
    Snapshot snap;
    snap.info.id = nextSnapshotId_++;
    snap.info.t = std::max(0.0, simA().time());
    snap.events = events_;
    snap.info.name = name.isEmpty() ? QStringLiteral("t = %1 s").arg(snap.info.t, 0, 'f', 2) : name;
    for (const auto& lp : lanes_) {
        Lane& l = *lp;
        SimulationSnapshot ms;
        try {
            ms = l.sim->snapshot();  // re-initialises CVODE at time(): the recipe says so too
        } catch (const std::exception& e) {
            fail(shortMessage(e.what()), snap.info.t);
            return;
        }
        RecipeEdit re{l.sim->sampleIndex(), runParams(l.params)};
        re.snapshot = true;
        l.recipe.edits.push_back(std::move(re));
        snap.lanes.push_back(LaneSnapshot{std::move(ms), l.params, l.base, l.recipe, l.reversals, l.liftOffs, l.kpi,
                                          l.scenarioKpi, l.samples, l.history.size()});
    }
    consoleSnapshots_.push_back({snap.info.id, console_ ? console_->clone() : nullptr, traineeEvents_, actions_, edits_});
    snapshots_.push_back(std::move(snap));
    emitSnapshots();
}

void SimWorker::backtrack(int snapshotId) {
    if (!ready()) return;
    auto it = std::find_if(snapshots_.begin(), snapshots_.end(), [&](const Snapshot& s) { return s.info.id == snapshotId; });
    if (it == snapshots_.end() || it->lanes.size() != lanes_.size()) return;
    flushBatch();  // the old run's last extents go out under the old run id
    mailbox_->take();  // edits aimed at the future that is discarded
    ++runId_;
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        Lane& l = *lanes_[i];
        const LaneSnapshot& s = it->lanes[i];
        l.sim->restore(s.sim);
        l.params = s.params;
        l.base = s.base;
        l.recipe = s.recipe;
        l.reversals = s.reversals;
        l.liftOffs = s.liftOffs;
        l.kpi = s.kpi;
        l.scenarioKpi = s.scenarioKpi;
        l.samples = s.samples;
        l.history.resize(s.markers);
        // the record of the new run id: the old rows up to the snapshot (copied, so the UI's
        // maps of the old files stay valid until it has switched)
        l.record->restart(runId_, s.samples);
        const SignalRow st = l.pending.staticRow;
        l.pending = SimBatch{};
        l.pending.runId = runId_;
        l.pending.lane = l.index;
        l.pending.dt = l.params[P::dt_out];
        l.pending.staticRow = st;
        l.pending.markers = l.history;
        if (it->events != events_) {
            // the timeline was edited since: the future follows the current one
            l.sim->setEventSchedule(EventSchedule(events_));
            RecipeEdit re{l.sim->sampleIndex(), runParams(l.params)};
            re.reschedule = true;
            re.events = events_;
            l.recipe.edits.push_back(std::move(re));
        }
    }
    const double t = it->info.t;
    // the console (instruments' filter, scorer) and the session log as they were then
    for (const ConsoleSnapshot& cs : consoleSnapshots_)
        if (cs.id == snapshotId) {
            console_ = cs.feed ? cs.feed->clone() : nullptr;
            traineeEvents_ = cs.traineeEvents;
            actions_ = cs.actions;
            edits_ = cs.edits;
        }
    snapshots_.erase(std::find_if(snapshots_.begin(), snapshots_.end(), [&](const Snapshot& s) { return s.info.t > t; }),
                     snapshots_.end());
    if (state_ == RunState::kFailed) state_ = RunState::kPaused;
    targetTime_ = simA().time();
    rtfWallNs_ = wall_.nsecsElapsed();
    rtfSimTime_ = simA().time();
    configureKpi();
    flushBatch();
    reportAll();
    emitSnapshots();
    emitStatus();
    emitKpi();
}

void SimWorker::emitSnapshots() {
    std::vector<SnapshotInfo> list;
    for (const Snapshot& s : snapshots_) list.push_back(s.info);
    toUi(&SimController::deliverSnapshots, list);
}

}  // namespace heavelab::ui
