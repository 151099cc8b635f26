// ReportKpiJob: the run report's KPI runs, off the UI thread. Each lane's scenario is run
// again from t = 0 to t_end exactly as `heavelab-cli run` does (Simulation + its events +
// MetricsRecorder, advanced in the CLI's 2-s chunks so the integrator stops at the same times
// and every digit matches), one pool task (and thread) per lane. progress() reports the share of
// simulated time done over all lanes; cancel() stops every lane at its next chunk. Thread: the
// object lives on the UI thread and its signals arrive there (queued); the runs go to the job's own
// QThreadPool, which the destructor cancels and joins.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QThreadPool>

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "model/analysis/metrics.h"
#include "model/io/scenario.h"

namespace heavelab::ui {

// The metrics of sc as `heavelab-cli run` computes them. atChunk(t) is called after each chunk
// with the simulated time reached; returning false abandons the run (nullopt). Throws
// std::exception (bad events, solver failure).
std::optional<MetricList> runScenarioMetrics(const Scenario& sc,
                                             const std::function<bool(double t)>& atChunk = {});

struct LaneKpis {
    MetricList metrics;
    QString error;  // why there are none (solver failure, bad events); empty if computed
};

class ReportKpiJob : public QObject {
    Q_OBJECT
  public:
    explicit ReportKpiJob(QObject* parent = nullptr);
    ~ReportKpiJob() override;
    ReportKpiJob(const ReportKpiJob&) = delete;
    ReportKpiJob& operator=(const ReportKpiJob&) = delete;

    // Starts one run per lane; false (nothing started) while a job is still running.
    bool start(std::vector<Scenario> lanes);
    void cancel();
    bool running() const { return state_ != nullptr; }
    // Valid after finished(true): one entry per lane, in lane order.
    const std::vector<LaneKpis>& results() const { return results_; }
    double elapsedMs() const { return elapsedMs_; }

  signals:
    void progress(double fraction);  // 0..1 over all lanes' simulated time
    void finished(bool completed);   // false: cancelled, results() is empty

  private:
    struct State;
    void onLaneDone();

    QThreadPool pool_;
    std::shared_ptr<State> state_;  // non-null while running
    std::vector<LaneKpis> results_;
    QElapsedTimer clock_;
    double elapsedMs_ = 0;
};

}  // namespace heavelab::ui
