// Metrics over the metric window; definitions in metrics.h. The HF RMS uses Eigen's FFT (kissfft
// backend, mixed radix: N = 40 000 = 2^6 5^4 is fast) and Parseval's identity.
#include "model/analysis/metrics.h"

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

// mean, extremes and population std of a stored column (two passes)
template <class Vec>
Stats statsOf(const Vec& w) {
    Stats s;
    if (w.empty()) return s;
    s.min = s.max = w.front();
    double sum = 0;
    for (const double v : w) {
        sum += v;
        s.min = std::min(s.min, v);
        s.max = std::max(s.max, v);
    }
    s.mean = sum / static_cast<double>(w.size());
    double var = 0;
    for (const double v : w) {
        const double d = v - s.mean;
        var += d * d;
    }
    s.std = std::sqrt(var / static_cast<double>(w.size()));  // population std
    s.pp = s.max - s.min;
    return s;
}

// mean and extremes of a running column (no std: none of them is reported)
Stats statsOf(const WindowColumns::Running& r) {
    Stats s;
    if (r.n == 0) return s;
    s.min = r.min;
    s.max = r.max;
    s.mean = r.sum / static_cast<double>(r.n);
    s.pp = r.max - r.min;
    return s;
}

// HF RMS (see metrics.h) with one FFT plan and one set of buffers for both columns: the plan's
// twiddles and the scratch vectors were a large share of the metrics' cost and page faults.
class HfRms {
public:
    template <class Vec>
    double operator()(const Vec& y, double dtOut, double fHf) {
        const std::size_t n = y.size();
        if (n < 2) return 0.0;
        double mean = 0;
        for (double v : y) mean += v;
        mean /= static_cast<double>(n);
        centred_.resize(n);
        for (std::size_t i = 0; i < n; ++i) centred_[i] = y[i] - mean;
        fft_.SetFlag(Eigen::FFT<double>::HalfSpectrum);
        spec_.resize(n / 2 + 1);
        fft_.fwd(spec_.data(), centred_.data(), static_cast<Eigen::Index>(n));  // bins 0 .. n/2
        const double nn = static_cast<double>(n);
        double acc = 0;
        for (std::size_t m = 1; 2 * m < n; ++m) {
            const double f = static_cast<double>(m) / (nn * dtOut);
            if (f >= fHf) acc += 2.0 * std::norm(spec_[m]);
        }
        if (n % 2 == 0) {
            const double fNyq = 0.5 / dtOut;
            if (fNyq >= fHf) acc += std::norm(spec_[n / 2]);
        }
        return std::sqrt(acc) / nn;
    }

    // Gives the plan and buffers back when they are larger than what is kept between runs.
    void trim(std::size_t keptSamples) {
        if (centred_.size() <= keptSamples) return;
        fft_.impl().clear();
        std::vector<double>().swap(centred_);
        std::vector<std::complex<double>>().swap(spec_);
    }

private:
    Eigen::FFT<double> fft_;
    std::vector<double> centred_;
    std::vector<std::complex<double>> spec_;
};

// Most samples a recorder reserves up front (address space only; see the constructor).
constexpr std::size_t kReservedSamples = std::size_t{1} << 20;

// One HF RMS workspace per thread, kept between runs up to this window: the next run on the
// thread (a sweep's next case, a benchmark's next iteration) reuses the FFT plan and the buffers
// instead of recomputing the twiddles and faulting fresh pages in.
constexpr std::size_t kKeptSamples = std::size_t{1} << 18;
HfRms& threadHfRms() {
    thread_local HfRms hf;
    return hf;
}

// The recorder's two columns, kept per thread between runs for the same reason.
struct SpareColumns {
    WindowColumns::Column bit, rope;
};
SpareColumns& threadSpareColumns() {
    thread_local SpareColumns spare;
    return spare;
}

// Samples in a window [k0, k1) (none when k1 <= k0).
long samplesIn(const MetricWindow& w) { return std::max(0L, w.k1 - w.k0); }

// Samples -> index k with t_k = k dt; robust to t/dt landing a hair below an integer.
long ceilIndex(double t, double dt) { return static_cast<long>(std::ceil(t / dt - 1e-9)); }

}  // namespace

MetricWindow metricWindow(const Params& p) {
    const double dt = p[P::dt_out];
    const double tEnd = p[P::t_end];
    double t0 = p[P::t_win0];
    if (tEnd - 1.0 < t0) t0 = tEnd / 2.0;  // too short a run -> its second half
    return {ceilIndex(t0, dt), ceilIndex(tEnd, dt)};
}

double highFrequencyRms(const std::vector<double>& y, double dtOut, double fHf) {
    HfRms& hf = threadHfRms();
    const double r = hf(y, dtOut, fHf);
    hf.trim(kKeptSamples);
    return r;
}

void WindowColumns::Running::add(double v) {
    if (n++ == 0) {
        min = max = v;
    } else {
        min = std::min(min, v);
        max = std::max(max, v);
    }
    sum += v;
}

void WindowColumns::add(const MetricSample& m) {
    if (m.bitLoad <= 0.0) ++offBottom;
    if (!bit.empty() && bit.back() > 0.0 && m.bitLoad <= 0.0) ++liftOffs;
    bit.push_back(m.bitLoad);
    rope.push_back(m.ropeLoad);
    stroke.add(m.stroke);
    act.add(m.actForce);
    bitPos.add(m.bitPos);
    comp.add(m.comp);
    block.add(m.block);
    subZ.add(m.subZ);
}

MetricList computeMetrics(const std::vector<MetricSample>& w, double dtOut, double fHf,
                          bool withSub) {
    WindowColumns cols;
    cols.bit.reserve(w.size());
    cols.rope.reserve(w.size());
    for (const auto& m : w) cols.add(m);
    return computeMetrics(cols, dtOut, fHf, withSub);
}

MetricList computeMetrics(const WindowColumns& w, double dtOut, double fHf, bool withSub) {
    constexpr double kN = 1e-3;
    constexpr double mm = 1e3;
    MetricList out;
    const Stats bit = statsOf(w.bit);
    const Stats rope = statsOf(w.rope);
    const Stats stroke = statsOf(w.stroke);
    const Stats act = statsOf(w.act);
    const Stats bitPos = statsOf(w.bitPos);
    const Stats comp = statsOf(w.comp);
    const Stats block = statsOf(w.block);
    const double n = w.bit.empty() ? 1.0 : static_cast<double>(w.bit.size());
    HfRms& hf = threadHfRms();

    out.emplace_back("bit_mean_kN", bit.mean * kN);
    out.emplace_back("bit_pp_kN", bit.pp * kN);
    out.emplace_back("bit_std_kN", bit.std * kN);
    out.emplace_back("bit_min_kN", bit.min * kN);
    out.emplace_back("bit_max_kN", bit.max * kN);
    out.emplace_back("off_bottom_frac", static_cast<double>(w.offBottom) / n);
    out.emplace_back("liftoffs", static_cast<double>(w.liftOffs));
    out.emplace_back("bit_hf_rms_kN", hf(w.bit, dtOut, fHf) * kN);
    out.emplace_back("rope_mean_kN", rope.mean * kN);
    out.emplace_back("rope_pp_kN", rope.pp * kN);
    out.emplace_back("rope_std_kN", rope.std * kN);
    out.emplace_back("rope_hf_rms_kN", hf(w.rope, dtOut, fHf) * kN);
    hf.trim(kKeptSamples);
    out.emplace_back("stroke_pp_m", stroke.pp);
    out.emplace_back("act_force_pp_kN", act.pp * kN);
    out.emplace_back("act_force_mean_kN", act.mean * kN);
    out.emplace_back("bit_disp_pp_mm", bitPos.pp * mm);
    out.emplace_back("comp_disp_pp_mm", comp.pp * mm);
    out.emplace_back("block_disp_pp_mm", block.pp * mm);
    if (withSub) {
        const Stats z = statsOf(w.subZ);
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
    const long n = samplesIn(win_);
    if (n > kMaxMetricSamples)
        throw std::invalid_argument(
            "the metric window [t_win0, t_end) = [" + formatValue(tWin0_) + ", " +
            formatValue(tEnd_) + ") s at dt_out = " + formatValue(dtOut_) + " s holds " +
            std::to_string(n) + " samples, more than the " + std::to_string(kMaxMetricSamples) +
            " the metrics can keep; raise t_win0 or dt_out, or shorten t_end");
    // reserved up front (address space only: pages are touched as samples arrive), capped so
    // a long window that stops early never holds the whole
    const auto reserve = std::min(static_cast<std::size_t>(n), kReservedSamples);
    SpareColumns& spare = threadSpareColumns();
    cols_.bit.swap(spare.bit);
    cols_.rope.swap(spare.rope);
    cols_.bit.reserve(reserve);
    cols_.rope.reserve(reserve);
}

MetricsRecorder::~MetricsRecorder() {
    if (cols_.bit.capacity() > kKeptSamples || cols_.rope.capacity() > kKeptSamples) return;
    SpareColumns& spare = threadSpareColumns();
    cols_.bit.clear();
    cols_.rope.clear();
    cols_.bit.swap(spare.bit);
    cols_.rope.swap(spare.rope);
}

std::string MetricsRecorder::emptyWindowWarning() const {
    // the window actually used (a run too short for t_win0 uses its second half)
    const double t0 = tEnd_ - 1.0 < tWin0_ ? tEnd_ / 2.0 : tWin0_;
    return "the metric window [" + formatValue(t0) + ", " + formatValue(tEnd_) +
           ") s (t_win0 = " + formatValue(tWin0_) + ", t_end = " + formatValue(tEnd_) +
           ") holds no output sample at dt_out = " + formatValue(dtOut_) +
           " s; the metrics are null";
}

void MetricsRecorder::onSample(const Sample& sample) {
    // samples arrive on the grid in order; index them rather than compare float times
    const long k = std::lround(sample.t / dtOut_);
    if (k >= win_.k0 && k < win_.k1) cols_.add(toMetricSample(sample.s));
}

MetricList MetricsRecorder::metrics() const {
    MetricList m = computeMetrics(cols_, dtOut_, fHf_, withSub_);
    if (cols_.bit.empty())
        for (auto& entry : m) entry.second = std::numeric_limits<double>::quiet_NaN();
    return m;
}

}  // namespace heavelab
