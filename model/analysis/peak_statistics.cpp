// Crests, their exceedance curve and the most probable maximum of a record; definitions and the
// narrow-band Gaussian assumption in peak_statistics.h.
#include "model/analysis/peak_statistics.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace heavelab {

PeakStatistics peakStatistics(std::span<const double> y, double dt) {
    if (y.size() < 2 || !(dt > 0))
        throw std::invalid_argument(
            "peak statistics need at least two samples and a positive sample interval");
    PeakStatistics s;
    const double n = static_cast<double>(y.size());
    for (double v : y) s.mean += v;
    s.mean /= n;
    double ss = 0;
    for (double v : y) ss += (v - s.mean) * (v - s.mean);
    s.std = std::sqrt(ss / n);
    s.duration = n * dt;
    const auto [lo, hi] = std::minmax_element(y.begin(), y.end());
    s.observedMin = *lo;
    s.observedMax = *hi;

    // a crest is the largest excursion between two up-crossings; the part before the first
    // up-crossing and after the last is an incomplete cycle and has none
    long upcrossings = 0;
    bool inCycle = false;
    double top = 0;
    for (std::size_t k = 1; k < y.size(); ++k) {
        const bool up = y[k - 1] < s.mean && y[k] >= s.mean;
        if (up) {
            if (inCycle) s.crests.push_back(top - s.mean);
            inCycle = true;
            top = y[k];
            ++upcrossings;
        } else if (inCycle) {
            top = std::max(top, y[k]);
        }
    }
    std::sort(s.crests.begin(), s.crests.end(), std::greater<>());
    s.upcrossingPeriod = upcrossings > 0 ? s.duration / static_cast<double>(upcrossings)
                                         : std::numeric_limits<double>::quiet_NaN();
    return s;
}

double rayleighExceedance(double x, double sigma) {
    if (x <= 0) return 1.0;
    return std::exp(-x * x / (2.0 * sigma * sigma));
}

namespace {
// sigma sqrt(2 ln N), N = duration / T_z; NaN below one crest
double extremeExcursion(const PeakStatistics& s, double duration) {
    const double count = duration / s.upcrossingPeriod;
    if (!(count >= 1.0)) return std::numeric_limits<double>::quiet_NaN();
    return s.std * std::sqrt(2.0 * std::log(count));
}
}  // namespace

double mostProbableMaximum(const PeakStatistics& s, double duration) {
    return s.mean + extremeExcursion(s, duration);
}

double mostProbableMinimum(const PeakStatistics& s, double duration) {
    return s.mean - extremeExcursion(s, duration);
}

std::vector<ExceedancePoint> exceedanceCurve(const PeakStatistics& s) {
    std::vector<ExceedancePoint> out;
    out.reserve(s.crests.size());
    const double n1 = static_cast<double>(s.crests.size()) + 1.0;
    for (std::size_t i = 0; i < s.crests.size(); ++i) {
        const double a = s.crests[i];
        out.push_back({a, static_cast<double>(i + 1) / n1, rayleighExceedance(a, s.std)});
    }
    return out;
}

}  // namespace heavelab
