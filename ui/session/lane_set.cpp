// The session's lanes in lockstep on lane A's sea (lane_set.h).
#include "ui/session/lane_set.h"

#include <QDir>

#include <algorithm>
#include <exception>

#include "model/run/lanes.h"
#include "ui/session/messages.h"
#include "ui/session/run_clock.h"
#include "ui/session/run_record.h"

namespace heavelab::ui {
namespace {

constexpr double kMaxChunk = 0.5;  // s of simulated time per advanceTo call

// Forwards a lane's samples and applied events to the listener, naming the lane.
class LaneSink : public SampleSink {
public:
    LaneSink(LaneListener& listener, Lane& lane) : listener_(listener), lane_(lane) {}
    void onSample(const Sample& s) override { listener_.onSample(lane_, s); }
    void onScheduledEvent(const ScenarioEvent& e, double t) override { listener_.onScheduledEvent(lane_, e, t); }

private:
    LaneListener& listener_;
    Lane& lane_;
};

}  // namespace

Lane::Lane() = default;
Lane::~Lane() = default;

void Lane::mark(const Marker& m) {
    pending.markers.push_back(m);
    history.push_back(m);
    if (history.size() > kMaxHistory) {
        // the oldest quarter at once: the erase stays amortised O(1) per marker
        const std::size_t n = kMaxHistory / 4;
        history.erase(history.begin(), history.begin() + static_cast<std::ptrdiff_t>(n));
        historyDropped += n;
    }
}

void Lane::clearHistory() {
    history.clear();
    historyDropped = 0;
}

void Lane::truncateHistory(std::size_t count) {
    history.resize(count > historyDropped ? std::min(count - historyDropped, history.size()) : 0);
}

Params runParams(const Params& p) {
    Params r = p;
    r.setRaw(P::t_end, kOpenEndTime);
    return r;
}

LaneSet::LaneSet(QString recordDir, LaneListener& listener) : recordDir_(std::move(recordDir)), listener_(listener) {}

LaneSet::~LaneSet() = default;

QString LaneSet::recordDirOf(const QString& recordDir, int lane) {
    return recordDir + QLatin1Char('/') + laneName(lane);
}

std::unique_ptr<Lane> LaneSet::makeLane(int index, const Params& params, const std::vector<ScenarioEvent>& events) {
    auto lane = std::make_unique<Lane>();
    lane->index = index;
    lane->params = index == 0 ? params : onTheSeaOf(params, a().base);
    lane->base = lane->params;
    lane->sim = std::make_unique<Simulation>(runParams(lane->params));  // throws on bad input
    if (!events.empty()) lane->sim->setEventSchedule(EventSchedule(events));
    lane->sink = std::make_unique<LaneSink>(listener_, *lane);
    const QString dir = recordDirOf(recordDir_, index);
    QDir().mkpath(dir);
    lane->record = std::make_unique<RecordWriter>(dir);
    return lane;
}

void LaneSet::add(const Params& params, const std::vector<ScenarioEvent>& events) {
    lanes_.push_back(makeLane(count(), params, events));
}

void LaneSet::clear() { lanes_.clear(); }

void LaneSet::remove(int lane) {
    lanes_.erase(lanes_.begin() + lane);
    // renumber and re-home the records of the lanes that moved up
    for (std::size_t i = 0; i < lanes_.size(); ++i) {
        Lane& l = *lanes_[i];
        if (l.index == static_cast<int>(i)) continue;
        l.index = static_cast<int>(i);
        l.record = std::make_unique<RecordWriter>(recordDirOf(recordDir_, l.index));
    }
}

void LaneSet::load(int lane, const Params& params, const std::vector<ScenarioEvent>* events) {
    const Params p = lane == 0 ? params : onTheSeaOf(params, a().base);
    std::vector<Params> besideA;  // lane A's new sea and events reach every lane
    if (lane == 0) {
        validateEvents(p, *events);  // throws "event N (t = ...): ..." before touching the run
        for (std::size_t i = 1; i < lanes_.size(); ++i) {
            besideA.push_back(runStartBesideA(lanes_[i]->base, lanes_[i]->base, p, *events));
            validateEvents(besideA.back(), *events);
        }
    }
    Lane& target = *lanes_[static_cast<std::size_t>(lane)];
    target.sim->reset(runParams(p));
    target.params = target.base = p;
    if (lane != 0) return;
    for (std::size_t i = 1; i < lanes_.size(); ++i) {
        Lane& l = *lanes_[i];
        l.base = l.params = besideA[i - 1];
        l.sim->reset(runParams(l.params));
    }
    for (const auto& l : lanes_) l->sim->setEventSchedule(EventSchedule(*events));
}

void LaneSet::resetKeepingParams() {
    for (const auto& l : lanes_) l->sim->reset(runParams(l->params));
}

void LaneSet::resetFromBase() {
    for (const auto& l : lanes_) {
        l->sim->reset(runParams(l->base));
        l->params = l->base;
    }
}

void LaneSet::beginRun(std::uint64_t runId, const std::vector<ScenarioEvent>& events) {
    for (const auto& lp : lanes_) {
        Lane& l = *lp;
        l.samples = 0;
        l.pending = SimBatch{};
        l.pending.runId = runId;
        l.pending.lane = l.index;
        l.pending.dt = l.params[P::dt_out];
        l.reversals.reset();
        l.liftOffs.reset();
        l.kpi.clear();
        l.scenarioKpi.configure(l.params);
        l.record->begin(runId);
        l.recipe = RunRecipe{runParams(l.params), {}, events};
        l.clearHistory();
    }
}

void LaneSet::configureKpi(double periods) {
    for (const auto& l : lanes_) l->kpi.configure(periods, kpiPeriod(l->params), l->params[P::dt_out]);
}

void LaneSet::reschedule(const std::vector<ScenarioEvent>& events) {
    for (const auto& l : lanes_) {
        const bool started = l->sim->sampleIndex() >= 0;
        l->sim->setEventSchedule(EventSchedule(events));  // past events stay past
        if (!started) {
            l->recipe.events = events;
        } else {
            RecipeEdit re{l->sim->sampleIndex(), runParams(l->params)};
            re.reschedule = true;
            re.events = events;
            l->recipe.edits.push_back(std::move(re));
        }
    }
}

std::vector<KpiResult> LaneSet::kpis(KpiMode mode, std::uint64_t runId) const {
    std::vector<KpiResult> out;
    for (const auto& l : lanes_) {
        const double fHf = l->params[P::f_hf];
        const bool sub = l->params.flag(P::sub_on);
        KpiResult r = mode == KpiMode::kScenarioWindow ? l->scenarioKpi.compute(runId, fHf, sub)
                                                       : l->kpi.compute(runId, fHf, sub);
        r.lane = l->index;
        out.push_back(std::move(r));
    }
    return out;
}

void LaneSet::recordStatus(RunStatus& st) const {
    for (const auto& l : lanes_) {
        st.recordBytes += l->record->bytesOnDisk();
        st.recordTrimmed = st.recordTrimmed || l->record->firstRow() > 0;
        if (st.recordError.isEmpty()) st.recordError = l->record->error();
    }
}

std::optional<LaneFailure> LaneSet::advanceTo(double t) {
    for (const auto& l : lanes_) {
        try {
            l->sim->advanceTo(t, *l->sink);
        } catch (const SimulationError& e) {
            const QString who = lanes_.size() > 1 ? QStringLiteral("lane %1: ").arg(laneName(l->index)) : QString();
            return LaneFailure{QStringLiteral("%1%2").arg(who, shortMessage(e.what())), e.time()};
        } catch (const std::exception& e) {
            return LaneFailure{shortMessage(e.what()), l->sim->time()};
        }
    }
    return std::nullopt;
}

std::optional<LaneFailure> LaneSet::advanceUntil(double target, std::int64_t deadlineNs, const QElapsedTimer& wall) {
    const double dt = a().params[P::dt_out];
    for (;;) {
        const double t = simA().time();
        if (simA().sampleIndex() >= 0 && t >= target - 0.5 * dt) return std::nullopt;
        // a chunk always covers at least one output interval, or a coarse dt_out would stall
        double next = std::min(target, t + std::max(kMaxChunk, dt));
        next = std::max(gridFloor(next, dt), 0.0);
        if (simA().sampleIndex() >= 0 && next <= t) return std::nullopt;
        if (next > kOpenEndTime) return LaneFailure{QStringLiteral("reached the end of the open-ended run"), t};
        if (auto f = advanceTo(next)) return f;
        if (wall.nsecsElapsed() >= deadlineNs) return std::nullopt;
    }
}

QString keyValues(const std::vector<std::pair<P, double>>& set) {
    QStringList parts;
    for (const auto& [id, v] : set) parts << QStringLiteral("%1=%2").arg(qstr(paramSpec(id).key), qstr(formatValue(v)));
    return parts.join(QStringLiteral(", "));
}

QString eventLabel(const ScenarioEvent& e) {
    return e.label.empty() ? keyValues(e.set) : QString::fromStdString(e.label);
}

QStringList keyNames(const std::vector<std::pair<P, double>>& set) {
    QStringList keys;
    for (const auto& kv : set) keys << qstr(paramSpec(kv.first).key);
    return keys;
}

ParamsReport paramsReport(int lane, EditEffect effect, QStringList keys, const Params& p, QString message, double t,
                          const Params* base) {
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

}  // namespace heavelab::ui
