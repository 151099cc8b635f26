// Metrics over the metric window of output samples (docs/model.md, section "Output signals
// and metrics").
//   mean, peak-to-peak (max - min), population std (divide by N), min, max;
//   off_bottom_frac = #(F_c <= 0)/N; liftoffs = #{k : F_c,k > 0 and F_c,k+1 <= 0};
//   HF RMS: DFT of the mean-removed window, bins with f_m = m/(N dt) >= f_hf kept (and their
//   mirrors), RMS of the inverse transform; by Parseval
//   HF_rms = sqrt( (2/N^2) sum_{m in M} |Y_m|^2 + (1/N^2)|Y_{N/2}|^2 ), M = {f_hf <= f_m, 1 <= m < N/2}.
// Names and definitions: docs/model.md, section "Output signals and metrics"; units kN for forces,
// m for the stroke, mm for displacements.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "model/physics/params.h"
#include "model/physics/signals.h"

namespace heavelab {

// The per-sample values the metrics need (SI units).
struct MetricSample {
    double bitLoad, ropeLoad, stroke, actForce, bitPos, comp, block, subZ;
};

using MetricList = std::vector<std::pair<std::string, double>>;  // output order of metricNames

// The metric window as sample indices [k0, k1) for a run of params.
struct MetricWindow {
    long k0 = 0;
    long k1 = 0;
};
MetricWindow metricWindow(const Params& p);

MetricList computeMetrics(const std::vector<MetricSample>& window, double dtOut, double fHf,
                          bool withSub);
// High-frequency RMS of y (same units as y).
double highFrequencyRms(const std::vector<double>& y, double dtOut, double fHf);
double metricValue(const MetricList& m, const std::string& name);  // throws if absent
// The metric names in output order (sub_z_* only withSub).
std::vector<std::string> metricNames(bool withSub);

// Per-column running extremes and sum (in sample order, so the same sums as a pass over the
// stored window) and the two columns whose std and HF RMS need the whole window.
struct WindowColumns {
    struct Running {
        double min = 0, max = 0, sum = 0;
        long n = 0;
        void add(double v);
    };
    using Column = std::vector<double>;
    Column bit, rope;  // F_c, T2 (N)
    Running stroke, act, bitPos, comp, block, subZ;
    long offBottom = 0, liftOffs = 0;
    void add(const MetricSample& m);
};
MetricList computeMetrics(const WindowColumns& w, double dtOut, double fHf, bool withSub);

// Largest metric window a recorder keeps (16 B per sample, so ~128 MB): 40 000 s at 5 ms.
// The HF RMS needs the whole window at once (one FFT), so a longer window is refused up front
// rather than failing with std::bad_alloc after hours of running.
inline constexpr long kMaxMetricSamples = 8'000'000;

// A sink that keeps the metric window of a run and computes its metrics.
class MetricsRecorder : public SampleSink {
public:
    // Throws std::invalid_argument naming t_win0, t_end and dt_out when the window holds more
    // than kMaxMetricSamples samples.
    explicit MetricsRecorder(const Params& p);
    // Leaves its columns to the next recorder on this thread (when they are not too large).
    ~MetricsRecorder() override;
    MetricsRecorder(const MetricsRecorder&) = delete;
    MetricsRecorder& operator=(const MetricsRecorder&) = delete;
    void onSample(const Sample& sample) override;
    // Every value NaN (JSON null) when the window is empty: no made-up numbers.
    MetricList metrics() const;
    std::size_t count() const { return cols_.bit.size(); }
    // The window [k0, k1) has no sample (e.g. dt_out as long as the run); metrics() are NaN.
    bool windowEmpty() const { return win_.k1 <= win_.k0; }
    // One sentence for a warning when windowEmpty(), naming t_win0, t_end and dt_out.
    std::string emptyWindowWarning() const;
private:
    MetricWindow win_;
    double tWin0_, tEnd_, dtOut_, fHf_;
    bool withSub_;
    WindowColumns cols_;  // only what the metrics need: 16 B per sample, not 64
};

MetricSample toMetricSample(const Signals& s);

}  // namespace heavelab
