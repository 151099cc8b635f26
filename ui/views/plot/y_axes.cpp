#include "ui/views/plot/y_axes.h"

#include <algorithm>

#include "ui/views/charts/chart_widget.h"

namespace heavelab::ui {
namespace {

// A readable smallest span per quantity (layout units: kN, m, mm, MPa), so a flat signal never
// gets an axis at noise scale.
double defaultSpan(const PlotChart& c, int axis) {
    const Quantity q = c.axes[static_cast<std::size_t>(axis)].quantity;
    double span = 1e-3;
    switch (q) {
        case Quantity::kLength: span = c.aboutStatic() ? 2.0 : 0.004; break;
        case Quantity::kVelocity: span = 0.01; break;
        case Quantity::kForce: span = 2.0; break;
        case Quantity::kPressure: span = 0.05; break;
        default: break;
    }
    return layoutToShown(q, c.aboutStatic(), span);
}

// The chart's own span (ChartConfig::minSpan) is in its default traces' unit: it holds only
// while the left axis shows that quantity in that y mode.
bool ownSpanApplies(const PlotChart& c, int index) {
    const auto defaults = defaultCharts();
    if (c.cfg.minSpan <= 0 || index < 0 || index >= static_cast<int>(defaults.size())) return false;
    const ChartConfig& d = defaults[static_cast<std::size_t>(index)];
    return !d.traces.empty() && traceInfo(d.traces.front()).quantity == c.axes[0].quantity &&
           c.aboutStatic() == (d.mode == YMode::kAboutStatic);
}

}  // namespace

void planAxes(PlotChart& c) {
    c.axes = {};
    c.shown.clear();
    c.axisOf.clear();
    for (Sig s : c.cfg.traces) {
        const Quantity qn = traceInfo(s).quantity;
        int axis = -1;
        for (int a = 0; a < 2; ++a) {
            AxisPlan& p = c.axes[static_cast<std::size_t>(a)];
            if (!p.used) {
                p = {true, qn};
                axis = a;
                break;
            }
            if (p.quantity == qn) {
                axis = a;
                break;
            }
        }
        if (axis < 0) continue;
        c.shown.push_back(s);
        c.axisOf.push_back(axis);
    }
}

void resetAxes(PlotChart& c, int index) {
    c.scaler[0] = AxisScaler(ownSpanApplies(c, index) ? layoutToShown(c.axes[0].quantity, c.aboutStatic(), c.cfg.minSpan)
                                                    : defaultSpan(c, 0));
    c.scaler[1] = AxisScaler(defaultSpan(c, 1));
    for (int a = 0; a < 2; ++a)
        c.w->setYAxis(a, niceRange(0, 1), c.axes[static_cast<std::size_t>(a)].used ? c.axisTitle(a) : QString());
    for (auto& s : c.scaler) s.reset();
}

void updateYAxes(PlotChart& c, std::size_t lanes, double now) {
    for (int a = 0; a < 2; ++a) {
        const AxisPlan& plan = c.axes[static_cast<std::size_t>(a)];
        if (!plan.used) {
            c.w->setYAxis(a, NiceRange{}, QString());
            continue;
        }
        const QString title = c.axisTitle(a);
        if (c.cfg.mode == YMode::kFixed && a == 0) {
            const double lo = layoutToShown(plan.quantity, false, c.cfg.fixedLo);
            const double hi = layoutToShown(plan.quantity, false, c.cfg.fixedHi);
            c.w->setYAxis(a, NiceRange{lo, hi, niceRange(lo, hi, kAxisTicks, 0).step}, title);
            continue;
        }
        FieldRange r;
        for (std::size_t j = 0; j < c.ranges.size(); ++j) {
            if (c.axisOf[j / std::max<std::size_t>(1, lanes)] != a || !c.ranges[j].valid) continue;
            if (!r.valid) r = c.ranges[j];
            else { r.min = std::min(r.min, c.ranges[j].min); r.max = std::max(r.max, c.ranges[j].max); }
        }
        if (!r.valid) {
            if (c.w->axisTitle(a) != title) c.w->setYAxis(a, niceRange(0, 1), title);
            continue;
        }
        AxisScaler& s = c.scaler[static_cast<std::size_t>(a)];
        if (s.update(r.min, r.max, now) || c.w->axisTitle(a) != title) c.w->setYAxis(a, s.range(), title);
    }
}

}  // namespace heavelab::ui
