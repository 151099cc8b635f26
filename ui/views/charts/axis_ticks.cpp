#include "ui/views/charts/axis_ticks.h"

#include <algorithm>
#include <cmath>

namespace heavelab::ui::charts {

NiceRange ticksForAxis(double lo, double hi, double axisPx,
                       const std::function<double(double value, int decimals)>& labelWidth, int maxTicks) {
    NiceRange r;
    for (int n = std::max(1, maxTicks); n >= 1; --n) {
        r = niceRange(lo, hi, n, 0.0);
        const int dec = decimalsForStep(r.step);
        const double w = std::max(labelWidth(r.lo, dec), labelWidth(r.hi, dec));
        const double spacing = hi > lo ? axisPx * r.step / (hi - lo) : axisPx;
        if (spacing >= w * (1.0 + kLabelGap)) break;
    }
    return r;
}

void padRange(double& lo, double& hi, bool log, double pad) {
    if (log && lo > 0.0 && hi > 0.0) {
        double a = std::log10(lo), b = std::log10(hi);
        const double m = b > a ? pad * (b - a) : 0.5;
        lo = std::pow(10.0, a - m);
        hi = std::pow(10.0, b + m);
        return;
    }
    const double m = hi > lo ? pad * (hi - lo) : (lo != 0.0 ? pad * std::abs(lo) : 0.5);
    lo -= m;
    hi += m;
}

}  // namespace heavelab::ui::charts
