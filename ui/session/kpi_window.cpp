#include "ui/session/kpi_window.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace heavelab::ui {

namespace {

std::size_t largestPrimeFactor(std::size_t n) {
    std::size_t largest = 1;
    for (std::size_t f = 2; f * f <= n; ++f)
        while (n % f == 0) {
            largest = f;
            n /= f;
        }
    return n > 1 ? std::max(largest, n) : largest;
}

}  // namespace

std::size_t fftFriendlyCount(std::size_t n) {
    constexpr std::size_t kMaxFactor = 50;  // up to here the FFT stays within a few n log n
    if (n < 2 || largestPrimeFactor(n) <= kMaxFactor) return n;
    std::size_t m = n;
    while (m > 1 && largestPrimeFactor(m) > 7) --m;
    return m;
}

double kpiPeriod(const Params& p) {
    return p.heaveType() == HeaveType::kJonswap ? p[P::Tp] : p[P::heave_T];
}

void KpiWindow::configure(double periods, double period, double dtOut) {
    periods_ = periods;
    period_ = period;
    dtOut_ = dtOut;
    const double n = std::round(periods * period / dtOut);
    capacity_ = static_cast<std::size_t>(std::max(1.0, n));
    while (samples_.size() > capacity_) {
        samples_.pop_front();
        ++firstK_;
    }
}

void KpiWindow::clear() {
    samples_.clear();
    firstK_ = 0;
}

void KpiWindow::push(long k, const MetricSample& m) {
    if (samples_.empty()) firstK_ = k;
    samples_.push_back(m);
    if (samples_.size() > capacity_) {
        samples_.pop_front();
        ++firstK_;
    }
}

KpiResult KpiWindow::compute(std::uint64_t runId, double fHf, bool withSub) const {
    KpiResult r;
    r.runId = runId;
    r.periods = periods_;
    r.period = period_;
    const std::size_t n = fftFriendlyCount(samples_.size());
    const std::size_t skip = samples_.size() - n;
    r.k0 = firstK_ + static_cast<long>(skip);
    r.k1 = firstK_ + static_cast<long>(samples_.size());
    r.t0 = static_cast<double>(r.k0) * dtOut_;
    r.t1 = static_cast<double>(r.k1 - 1) * dtOut_;
    r.partial = samples_.size() < capacity_;
    if (samples_.size() < 2) {
        r.unavailable = QStringLiteral("no samples yet");
        return r;
    }
    const std::vector<MetricSample> window(samples_.begin() + static_cast<std::ptrdiff_t>(skip),
                                           samples_.end());
    r.metrics = computeMetrics(window, dtOut_, fHf, withSub);
    return r;
}

void ScenarioKpiWindow::configure(const Params& scenario) {
    win_ = metricWindow(scenario);
    dtOut_ = scenario[P::dt_out];
    t0_ = scenario[P::t_win0];
    t1_ = scenario[P::t_end];
    tooLong_ = win_.k1 - win_.k0 > static_cast<long>(kMaxSamples);
    samples_.clear();
}

void ScenarioKpiWindow::push(long k, const MetricSample& m) {
    if (tooLong_ || k < win_.k0 || k >= win_.k1) return;
    // samples arrive in order from k0 on; a gap (never expected) would misalign the window
    if (static_cast<long>(samples_.size()) != k - win_.k0) return;
    samples_.push_back(m);
}

KpiResult ScenarioKpiWindow::compute(std::uint64_t runId, double fHf, bool withSub) const {
    KpiResult r;
    r.runId = runId;
    r.mode = KpiMode::kScenarioWindow;
    r.windowStart = t0_;
    r.windowEnd = t1_;
    r.k0 = win_.k0;
    r.k1 = win_.k0 + static_cast<long>(samples_.size());
    r.t0 = static_cast<double>(r.k0) * dtOut_;
    r.t1 = static_cast<double>(r.k1 - 1) * dtOut_;
    r.partial = r.k1 < win_.k1;
    if (tooLong_) {
        r.unavailable = QStringLiteral("the window [t_win0, t_end) has more than %1 samples; "
                                       "use heavelab-cli run").arg(kMaxSamples);
        return r;
    }
    if (win_.k1 <= win_.k0) {
        r.unavailable = QStringLiteral("empty window: t_win0 = %1 s is not below t_end = %2 s")
                            .arg(t0_).arg(t1_);
        return r;
    }
    if (samples_.size() < 2) {
        r.unavailable = QStringLiteral("waiting for t_win0 = %1 s").arg(t0_);
        return r;
    }
    r.metrics = computeMetrics(samples_, dtOut_, fHf, withSub);
    return r;
}

}  // namespace heavelab::ui
