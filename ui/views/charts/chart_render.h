// Vector rendering of a time chart into any QPainter (PDF, SVG, image), without a window: the
// report writer's charts (ui/views/report/). The chart is a ChartWidget (Qt Charts stays inside
// ui/views/charts/) laid out off screen at logicalSize (96-dpi pixels: fixes the proportion of
// text to plot) and its scene painted into the target, so lines and text stay vector graphics
// on a QPdfWriter or QSvgGenerator.
// Thread: UI thread (creates a widget).
#pragma once

#include <QList>
#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <QString>

#include <array>
#include <utility>
#include <vector>

#include "ui/views/axis_scaler.h"
#include "ui/views/charts/chart_widget.h"

class QPainter;

namespace heavelab::ui {

struct TimeChartSpec {
    double t0 = 0, t1 = 1;                  // s, the time axis
    std::vector<ChartWidget::Line> lines;   // legend name, colour, axis 0/1, dash style
    std::vector<QList<QPointF>> points;     // one polyline per line: (t s, display value)
    std::array<QString, 2> yTitle{};        // left, right; an empty title hides that axis
    std::array<NiceRange, 2> y{};           // ranges of the axes (niceRange() of the data)
    QString timeTitle = QStringLiteral("Time [s]");
    std::vector<std::pair<double, QString>> events;  // labelled vertical lines (t s, label)
    QSizeF logicalSize{900, 300};
};

// Sets y[a] from the points of the lines on axis a (niceRange, at least minSpan wide); an axis
// without points keeps its range.
void fitTimeChartAxes(TimeChartSpec& spec, double minSpan = 0);
void renderTimeChartVector(QPainter& painter, const QRectF& target, const TimeChartSpec& spec);

}  // namespace heavelab::ui
