#include "ui/views/axis_scaler.h"

#include <algorithm>
#include <cmath>

namespace heavelab::ui {

NiceRange niceRange(double lo, double hi, int maxTicks, double pad) {
    if (!(hi >= lo)) std::swap(lo, hi);
    const double margin = pad * (hi - lo);
    lo -= margin;
    hi += margin;
    const double span = hi - lo;
    const double raw = span / std::max(1, maxTicks);
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = 10 * mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0}) {
        if (m * mag >= raw * (1 - 1e-9)) {
            step = m * mag;
            break;
        }
    }
    NiceRange r;
    r.step = step;
    r.lo = std::floor(lo / step + 1e-9) * step;
    r.hi = std::ceil(hi / step - 1e-9) * step;
    if (r.hi <= r.lo) r.hi = r.lo + step;
    return r;
}

int decimalsForStep(double step) {
    for (int d = 0; d < 9; ++d) {
        const double scaled = step * std::pow(10.0, d);
        if (std::abs(scaled - std::round(scaled)) < 1e-6 * std::max(1.0, scaled)) return d;
    }
    return 9;
}

bool AxisScaler::update(double dataMin, double dataMax, double now) {
    if (!std::isfinite(dataMin) || !std::isfinite(dataMax)) return false;
    // a flat signal still gets a readable range around its value
    if (dataMax - dataMin < minSpan_) {
        const double mid = 0.5 * (dataMin + dataMax);
        dataMin = mid - 0.5 * minSpan_;
        dataMax = mid + 0.5 * minSpan_;
    }
    // the data plus its margin must fit; the axis is never padded twice
    const double margin = kAxisPadding * (dataMax - dataMin);
    const double lo = dataMin - margin, hi = dataMax + margin;
    const NiceRange fit = niceRange(lo, hi, kAxisTicks, 0.0);
    if (!valid_) {
        range_ = fit;
        valid_ = true;
        smallSince_ = -1;
        return true;
    }
    // grow at once, never clip (nor touch the frame): the union of the current range and the
    // data with its margin
    if (lo < range_.lo || hi > range_.hi) {
        range_ = niceRange(std::min(lo, range_.lo), std::max(hi, range_.hi), kAxisTicks, 0.0);
        // a jump rather than growth: refit to the data
        if ((fit.hi - fit.lo) < kShrinkFraction * (range_.hi - range_.lo)) range_ = fit;
        smallSince_ = -1;
        return true;
    }
    // shrink only after the data has stayed small for a while
    const bool small = (dataMax - dataMin) < kShrinkFraction * (range_.hi - range_.lo) &&
                       (fit.hi - fit.lo) < (range_.hi - range_.lo);
    if (!small) {
        smallSince_ = -1;
        return false;
    }
    if (smallSince_ < 0) smallSince_ = now;
    if (now - smallSince_ < kShrinkDelay) return false;
    range_ = fit;
    smallSince_ = -1;
    return true;
}

}  // namespace heavelab::ui
