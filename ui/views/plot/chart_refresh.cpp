#include "ui/views/plot/chart_refresh.h"

#include <algorithm>

#include "ui/session/run_store.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/plot/y_axes.h"

namespace heavelab::ui {

RefreshWindow refreshWindow(const RunStore& laneA, TimeRange view, double plotWidth) {
    RefreshWindow w{view, plotWidth, laneA.lowerBound(view.start), laneA.lowerBound(view.end)};
    if (w.k0 > laneA.firstRow()) --w.k0;
    if (w.k1 < laneA.rows()) ++w.k1;
    return w;
}

int drawPlotChart(PlotChart& c, const std::vector<const RunStore*>& stores, const RefreshWindow& win, bool live,
                  double now) {
    const double a = win.view.start, b = win.view.end;
    const double bucket = kBucketPx * (b - a) / win.plotWidth;
    const SignalRow& st = stores.front()->staticRow();
    for (std::size_t i = 0; i < c.shown.size(); ++i) {
        const DisplayScale ds = c.scaleOf(c.axisOf[i]);
        const auto s = static_cast<std::size_t>(c.shown[i]);
        c.fields[i] = {c.shown[i], ds.factor, c.aboutStatic() ? static_cast<double>(st[s]) : 0.0};
    }
    const std::size_t nl = stores.size(), nt = c.shown.size();
    c.points.assign(nt * nl, {});
    c.ranges.assign(nt * nl, {});
    for (std::size_t l = 0; l < nl; ++l) {
        if (l > 0 && c.aboutStatic()) {
            const SignalRow& sl = stores[l]->staticRow();
            for (std::size_t i = 0; i < nt; ++i) c.fields[i].offset = sl[static_cast<std::size_t>(c.shown[i])];
        }
        decimateMinMax(*stores[l], win.k0, win.k1, bucket, a, b, c.fields, c.lanePoints, c.laneRanges);
        for (std::size_t i = 0; i < nt; ++i) {
            c.points[i * nl + l] = std::move(c.lanePoints[i]);
            c.ranges[i * nl + l] = c.laneRanges[i];
        }
    }
    // axes before data: the simplification needs the final pixel scale; emptying the series
    // first makes the axis changes free (Qt Charts re-maps attached series)
    for (int i = 0; i < c.w->lineCount(); ++i) c.w->setLinePoints(i, {});
    c.w->setTimeRange(a, b);
    if (!live)
        for (auto& sc : c.scaler) sc.reset();
    updateYAxes(c, nl, now);
    const double sx = win.plotWidth / (b - a);
    int points = 0;
    for (std::size_t j = 0; j < c.points.size(); ++j) {
        const NiceRange yr = c.w->yRange(c.axisOf[j / nl]);
        const double sy = c.w->plotArea().height() / std::max(1e-12, yr.hi - yr.lo);
        simplifyPolyline(c.points[j], sx, sy, kSimplifyTolerancePx);
        c.w->setLinePoints(static_cast<int>(j), c.points[j]);
        points += static_cast<int>(c.points[j].size());
    }
    return points;
}

}  // namespace heavelab::ui
