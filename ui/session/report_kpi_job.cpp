#include "ui/session/report_kpi_job.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>

#include "model/run/events.h"
#include "model/run/simulation.h"
#include "ui/session/messages.h"
#include "ui/session/session_types.h"

namespace heavelab::ui {
namespace {

// `heavelab-cli run` advances in chunks of this much simulated time (run_command.cpp); the
// same chunks here keep the integrator's stop points, hence every digit, identical.
constexpr double kRunChunkSeconds = 2.0;

}  // namespace

std::optional<MetricList> runScenarioMetrics(const Scenario& sc,
                                             const std::function<bool(double t)>& atChunk) {
    const Params& p = sc.params;
    validateEvents(p, sc.events);
    Simulation sim(p);
    sim.setEventSchedule(EventSchedule(sc.events));
    MetricsRecorder recorder(p);
    const double tEnd = p[P::t_end];
    const double dtOut = p[P::dt_out];
    const long perChunk = std::max(1L, std::lround(kRunChunkSeconds / dtOut));
    for (long chunk = 1;; ++chunk) {
        const double t = std::min(static_cast<double>(chunk * perChunk) * dtOut, tEnd);
        sim.advanceTo(t, recorder);
        if (atChunk && !atChunk(t)) return std::nullopt;
        if (t >= tEnd) break;
    }
    return recorder.metrics();
}

// What the pool tasks share with the job: written by the tasks, read on the UI thread once
// `remaining` reached zero (its release/acquire orders the results).
struct ReportKpiJob::State {
    std::atomic<bool> cancel{false};
    std::atomic<int> remaining{0};
    std::vector<Scenario> lanes;
    std::vector<LaneKpis> results;
    std::unique_ptr<std::atomic<double>[]> reached;  // simulated time per lane
    double totalTime = 0;

    double fraction() const {
        double done = 0;
        for (std::size_t l = 0; l < lanes.size(); ++l)
            done += reached[l].load(std::memory_order_relaxed);
        return totalTime > 0 ? std::min(1.0, done / totalTime) : 1.0;
    }
};

ReportKpiJob::ReportKpiJob(QObject* parent) : QObject(parent) {
    // the lanes' runs are independent models: one thread each
    pool_.setMaxThreadCount(kMaxLanes);
}

ReportKpiJob::~ReportKpiJob() {
    cancel();
    pool_.waitForDone();  // a cancelled run stops within one chunk
}

bool ReportKpiJob::start(std::vector<Scenario> lanes) {
    if (running()) return false;
    results_.clear();
    auto st = std::make_shared<State>();
    st->lanes = std::move(lanes);
    st->results.resize(st->lanes.size());
    st->reached = std::make_unique<std::atomic<double>[]>(st->lanes.size());
    for (std::size_t l = 0; l < st->lanes.size(); ++l) {
        st->reached[l].store(0.0);
        st->totalTime += std::max(0.0, st->lanes[l].params[P::t_end]);
    }
    st->remaining.store(static_cast<int>(st->lanes.size()));
    state_ = st;
    clock_.start();
    emit progress(0.0);
    if (st->lanes.empty()) {
        QMetaObject::invokeMethod(this, &ReportKpiJob::onLaneDone, Qt::QueuedConnection);
        return true;
    }
    for (std::size_t l = 0; l < st->lanes.size(); ++l) {
        pool_.start([this, st, l] {
            LaneKpis& out = st->results[l];
            try {
                const auto m = runScenarioMetrics(st->lanes[l], [this, &st, l](double t) {
                    st->reached[l].store(t, std::memory_order_relaxed);
                    // read when delivered: the UI thread sees a share that only grows
                    QMetaObject::invokeMethod(
                        this, [this, st] { emit progress(st->fraction()); }, Qt::QueuedConnection);
                    return !st->cancel.load(std::memory_order_relaxed);
                });
                if (m) out.metrics = *m;
            } catch (const std::exception& e) {
                out.error = shortMessage(e.what());
            }
            if (st->remaining.fetch_sub(1, std::memory_order_acq_rel) == 1)
                QMetaObject::invokeMethod(this, &ReportKpiJob::onLaneDone, Qt::QueuedConnection);
        });
    }
    return true;
}

void ReportKpiJob::cancel() {
    if (state_) state_->cancel.store(true);
}

void ReportKpiJob::onLaneDone() {
    if (!state_ || state_->remaining.load(std::memory_order_acquire) > 0) return;
    const std::shared_ptr<State> st = std::move(state_);
    elapsedMs_ = static_cast<double>(clock_.nsecsElapsed()) * 1e-6;
    const bool completed = !st->cancel.load();
    if (completed) results_ = std::move(st->results);
    emit finished(completed);
}

}  // namespace heavelab::ui
