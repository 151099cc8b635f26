// The sliding KPI window of the worker: the latest samples of the run, as MetricSample, over
// N heave periods (N * heave_T, or N * Tp for an irregular sea). compute() hands exactly these
// samples to the model's computeMetrics(), so the numbers are those heavelab-cli would report
// for the same samples.
// The high-frequency RMS uses an FFT whose cost grows with the largest prime factor of the
// sample count; when that factor is large (a prime count while the window fills, or an odd
// heave period), the window is shortened to the nearest 7-smooth count (at most a few percent
// fewer samples). The result always states the exact sample range [k0, k1) it covers.
// Thread: owned by the SimWorker (worker thread).
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "ui/session/session_types.h"

namespace heavelab::ui {

class KpiWindow {
public:
    // periods: N; period: heave period in s; dtOut: sample interval in s.
    void configure(double periods, double period, double dtOut);
    void clear();
    void push(long k, const MetricSample& m);
    std::size_t size() const { return samples_.size(); }
    std::size_t capacity() const { return capacity_; }
    double periods() const { return periods_; }
    double period() const { return period_; }

    KpiResult compute(std::uint64_t runId, double fHf, bool withSub) const;

private:
    std::deque<MetricSample> samples_;
    long firstK_ = 0;
    std::size_t capacity_ = 1;
    double periods_ = 5, period_ = 10, dtOut_ = 0.005;
};

// The scenario's metric window, [t_win0, t_end): the samples heavelab-cli run
// would use, kept as doubles while the live run passes through it, so that the KPIs equal the
// CLI's numbers exactly (for an unedited run). Windows longer than kMaxSamples (about 30 min at
// 200 Hz, 23 MB) are refused with a reason rather than held.
class ScenarioKpiWindow {
public:
    static constexpr std::size_t kMaxSamples = 360'000;
    void configure(const Params& scenario);  // the user's parameters (their t_end)
    void clear() { samples_.clear(); }
    void push(long k, const MetricSample& m);
    KpiResult compute(std::uint64_t runId, double fHf, bool withSub) const;

private:
    std::vector<MetricSample> samples_;
    MetricWindow win_;
    double dtOut_ = 0.005, t0_ = 0, t1_ = 0;
    bool tooLong_ = false;
};

// Number of samples actually used for a window of n samples (see above).
std::size_t fftFriendlyCount(std::size_t n);

// Heave period the KPI window is measured in: heave_T, or Tp for JONSWAP.
double kpiPeriod(const Params& p);

}  // namespace heavelab::ui
