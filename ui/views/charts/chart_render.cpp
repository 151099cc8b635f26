#include "ui/views/charts/chart_render.h"

#include <QCoreApplication>
#include <QEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>

namespace heavelab::ui {

void fitTimeChartAxes(TimeChartSpec& spec, double minSpan) {
    for (int a = 0; a < 2; ++a) {
        double lo = 1e300, hi = -1e300;
        for (std::size_t i = 0; i < spec.lines.size() && i < spec.points.size(); ++i) {
            if (spec.lines[i].axis != a) continue;
            for (const QPointF& p : spec.points[i]) {
                if (!std::isfinite(p.y())) continue;
                lo = std::min(lo, p.y());
                hi = std::max(hi, p.y());
            }
        }
        if (lo > hi) continue;
        if (hi - lo < minSpan) {
            const double mid = 0.5 * (lo + hi);
            lo = mid - 0.5 * minSpan;
            hi = mid + 0.5 * minSpan;
        }
        spec.y[static_cast<std::size_t>(a)] = niceRange(lo, hi);
    }
}

void renderTimeChartVector(QPainter& painter, const QRectF& target, const TimeChartSpec& spec) {
    ChartWidget chart;
    // laid out and painted off screen only: never a visible window, also under a real display
    chart.setAttribute(Qt::WA_DontShowOnScreen);
    chart.resize(spec.logicalSize.toSize());
    chart.setSeries(spec.lines, {});
    for (std::size_t i = 0; i < spec.lines.size() && i < spec.points.size(); ++i)
        chart.setLinePoints(static_cast<int>(i), spec.points[i]);
    chart.setTimeRange(spec.t0, spec.t1);
    chart.setTimeAxisLabels(true, spec.timeTitle);
    chart.setYAxis(0, spec.y[0], spec.yTitle[0]);
    chart.setYAxis(1, spec.y[1], spec.yTitle[1]);
    chart.setEventLines(spec.events);
    chart.show();
    // the chart's posted layout requests (and the widget's queued relayout) run before painting
    for (int i = 0; i < 3; ++i) {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
    }
    chart.renderTo(painter, target);
}

}  // namespace heavelab::ui
