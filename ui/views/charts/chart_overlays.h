// Pieces both Qt Charts adapters (ChartWidget, BodeChart) need; internal to ui/views/charts/.
//  * setFixedPlotArea: a fixed plot area that really takes effect after a resize. Qt Charts lays
//    out axes and legend only when its current geometry equals the fixed area, so a new area
//    set while the chart still had the old one left them at the old size: automatic layout
//    first, then the fixed area again.
//  * legendRowsBottom: where the rows a legend wraps its markers into end.
//  * VerticalMarkers: labelled vertical lines (edits and events; natural frequencies) kept as a
//    pool of graphics items on the chart.
// Thread: UI thread only.
#pragma once

#include <QColor>
#include <QRectF>
#include <QString>

#include <functional>
#include <utility>
#include <vector>

class QChart;
class QLegend;
class QGraphicsLineItem;
class QGraphicsSimpleTextItem;

namespace heavelab::ui::charts {

void setFixedPlotArea(QChart* chart, const QSizeF& size, const QRectF& area);

// The bottom of what the legend draws (its markers as laid out), in its parent's (the chart's)
// coordinates; 0 for an empty legend.
double legendRowsBottom(const QLegend& legend);

class VerticalMarkers {
public:
    VerticalMarkers(QChart* chart, QColor color, Qt::PenStyle style, double z)
        : chart_(chart), color_(color), style_(style), z_(z) {}
    // Lines at the markers' x values inside [lo, hi]; xOf maps a value to chart x. Labels
    // are stacked labelRows deep so that neighbours do not overwrite each other; firstRow
    // continues the stacking of another set of markers on the same chart.
    void place(const std::vector<std::pair<double, QString>>& markers,
               const std::function<double(double)>& xOf, const QRectF& area, double lo, double hi,
               bool labels, int labelRows = 1, int firstRow = 0);

private:
    QChart* chart_;
    QColor color_;
    Qt::PenStyle style_;
    double z_;
    std::vector<std::pair<QGraphicsLineItem*, QGraphicsSimpleTextItem*>> items_;
};

}  // namespace heavelab::ui::charts
