// Metrics of model-spec 12.3; definitions in metrics.h. The HF RMS uses Eigen's FFT (kissfft
// backend, mixed radix: N = 40 000 = 2^6 5^4 is fast) and Parseval's identity.
#include "metrics.h"

#include <unsupported/Eigen/FFT>

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <stdexcept>

namespace heavelab {
namespace {

struct Stats {
    double mean = 0, pp = 0, std = 0, min = 0, max = 0;
};

template <class Get>
Stats statsOf(const std::vector<MetricSample>& w, Get get) {
    Stats s;
    if (w.empty()) return s;
    s.min = s.max = get(w.front());
    double sum = 0;
    for (const auto& m : w) {
        const double v = get(m);
        sum += v;
        s.min = std::min(s.min, v);
        s.max = std::max(s.max, v);
    }
    s.mean = sum / static_cast<double>(w.size());
    double var = 0;
    for (const auto& m : w) {
        const double d = get(m) - s.mean;
        var += d * d;
    }
    s.std = std::sqrt(var / static_cast<double>(w.size()));  // population std
    s.pp = s.max - s.min;
    return s;
}

template <class Get>
std::vector<double> column(const std::vector<MetricSample>& w, Get get) {
    std::vector<double> v;
    v.reserve(w.size());
    for (const auto& m : w) v.push_back(get(m));
    return v;
}

// Samples -> index k with t_k = k dt; robust to t/dt landing a hair below an integer.
long ceilIndex(double t, double dt) { return static_cast<long>(std::ceil(t / dt - 1e-9)); }

}  // namespace

MetricWindow metricWindow(const Params& p) {
    const double dt = p[P::dt_out];
    const double tEnd = p[P::t_end];
    double t0 = p[P::t_win0];
    if (tEnd - 1.0 < t0) t0 = tEnd / 2.0;  // spec 12.2: too short a run -> second half
    return {ceilIndex(t0, dt), ceilIndex(tEnd, dt)};
}

double highFrequencyRms(const std::vector<double>& y, double dtOut, double fHf) {
    const std::size_t n = y.size();
    if (n < 2) return 0.0;
    double mean = 0;
    for (double v : y) mean += v;
    mean /= static_cast<double>(n);
    std::vector<double> centred(n);
    for (std::size_t i = 0; i < n; ++i) centred[i] = y[i] - mean;
    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    std::vector<std::complex<double>> spec;
    fft.fwd(spec, centred);  // bins 0 .. n/2
    const double nn = static_cast<double>(n);
    double acc = 0;
    for (std::size_t m = 1; 2 * m < n; ++m) {
        const double f = static_cast<double>(m) / (nn * dtOut);
        if (f >= fHf) acc += 2.0 * std::norm(spec[m]);
    }
    if (n % 2 == 0) {
        const double fNyq = 0.5 / dtOut;
        if (fNyq >= fHf) acc += std::norm(spec[n / 2]);
    }
    return std::sqrt(acc) / nn;
}

MetricList computeMetrics(const std::vector<MetricSample>& w, double dtOut, double fHf,
                          bool withSub) {
    constexpr double kN = 1e-3;
    constexpr double mm = 1e3;
    MetricList out;
    const Stats bit = statsOf(w, [](const MetricSample& m) { return m.bitLoad; });
    const Stats rope = statsOf(w, [](const MetricSample& m) { return m.ropeLoad; });
    const Stats stroke = statsOf(w, [](const MetricSample& m) { return m.stroke; });
    const Stats act = statsOf(w, [](const MetricSample& m) { return m.actForce; });
    const Stats bitPos = statsOf(w, [](const MetricSample& m) { return m.bitPos; });
    const Stats comp = statsOf(w, [](const MetricSample& m) { return m.comp; });
    const Stats block = statsOf(w, [](const MetricSample& m) { return m.block; });

    long offBottom = 0, liftOffs = 0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        if (w[i].bitLoad <= 0.0) ++offBottom;
        if (i + 1 < w.size() && w[i].bitLoad > 0.0 && w[i + 1].bitLoad <= 0.0) ++liftOffs;
    }
    const double n = w.empty() ? 1.0 : static_cast<double>(w.size());

    out.emplace_back("bit_mean_kN", bit.mean * kN);
    out.emplace_back("bit_pp_kN", bit.pp * kN);
    out.emplace_back("bit_std_kN", bit.std * kN);
    out.emplace_back("bit_min_kN", bit.min * kN);
    out.emplace_back("bit_max_kN", bit.max * kN);
    out.emplace_back("off_bottom_frac", static_cast<double>(offBottom) / n);
    out.emplace_back("liftoffs", static_cast<double>(liftOffs));
    out.emplace_back("bit_hf_rms_kN",
                     highFrequencyRms(column(w, [](const MetricSample& m) { return m.bitLoad; }), dtOut, fHf) * kN);
    out.emplace_back("rope_mean_kN", rope.mean * kN);
    out.emplace_back("rope_pp_kN", rope.pp * kN);
    out.emplace_back("rope_std_kN", rope.std * kN);
    out.emplace_back("rope_hf_rms_kN",
                     highFrequencyRms(column(w, [](const MetricSample& m) { return m.ropeLoad; }), dtOut, fHf) * kN);
    out.emplace_back("stroke_pp_m", stroke.pp);
    out.emplace_back("act_force_pp_kN", act.pp * kN);
    out.emplace_back("act_force_mean_kN", act.mean * kN);
    out.emplace_back("bit_disp_pp_mm", bitPos.pp * mm);
    out.emplace_back("comp_disp_pp_mm", comp.pp * mm);
    out.emplace_back("block_disp_pp_mm", block.pp * mm);
    if (withSub) {
        const Stats z = statsOf(w, [](const MetricSample& m) { return m.subZ; });
        out.emplace_back("sub_z_mean_m", z.mean);
        out.emplace_back("sub_z_pp_mm", z.pp * mm);
    }
    return out;
}

double metricValue(const MetricList& m, const std::string& name) {
    for (const auto& [k, v] : m)
        if (k == name) return v;
    throw std::out_of_range("no metric named '" + name + "'");
}

std::vector<std::string> metricNames(bool withSub) {
    std::vector<std::string> names;
    for (auto& [k, v] : computeMetrics(std::vector<MetricSample>(2, MetricSample{}), 1.0, 0.1, withSub))
        names.push_back(k);
    return names;
}

MetricSample toMetricSample(const Signals& s) {
    return {s.bitLoad, s.ropeLoad, s.stroke, s.actForce, s.bitPos, s.comp, s.block, s.subZ};
}

MetricsRecorder::MetricsRecorder(const Params& p)
    : win_(metricWindow(p)),
      tWin0_(p[P::t_win0]),
      tEnd_(p[P::t_end]),
      dtOut_(p[P::dt_out]),
      fHf_(p[P::f_hf]),
      withSub_(p.flag(P::sub_on)) {
    const long n = std::max(0L, win_.k1 - win_.k0);
    if (n > kMaxMetricSamples)
        throw std::invalid_argument(
            "the metric window [t_win0, t_end) = [" + formatValue(tWin0_) + ", " +
            formatValue(tEnd_) + ") s at dt_out = " + formatValue(dtOut_) + " s holds " +
            std::to_string(n) + " samples, more than the " + std::to_string(kMaxMetricSamples) +
            " the metrics can keep; raise t_win0 or dt_out, or shorten t_end");
    // grown as samples arrive (capped reserve): a run that stops early never holds the whole
    window_.reserve(static_cast<std::size_t>(std::min(n, 1L << 16)));
}

std::string MetricsRecorder::emptyWindowWarning() const {
    // the window actually used (spec 12.2: a run too short for t_win0 uses its second half)
    const double t0 = tEnd_ - 1.0 < tWin0_ ? tEnd_ / 2.0 : tWin0_;
    return "the metric window [" + formatValue(t0) + ", " + formatValue(tEnd_) +
           ") s (t_win0 = " + formatValue(tWin0_) + ", t_end = " + formatValue(tEnd_) +
           ") holds no output sample at dt_out = " + formatValue(dtOut_) +
           " s; the metrics are null";
}

void MetricsRecorder::onSample(const Sample& sample) {
    // samples arrive on the grid in order; index them rather than compare float times
    const long k = std::lround(sample.t / dtOut_);
    if (k >= win_.k0 && k < win_.k1) window_.push_back(toMetricSample(sample.s));
}

MetricList MetricsRecorder::metrics() const {
    MetricList m = computeMetrics(window_, dtOut_, fHf_, withSub_);
    if (window_.empty())
        for (auto& entry : m) entry.second = std::numeric_limits<double>::quiet_NaN();
    return m;
}

}  // namespace heavelab
