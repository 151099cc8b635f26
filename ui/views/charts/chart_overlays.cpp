#include "ui/views/charts/chart_overlays.h"

#include <QtCharts/QChart>
#include <QtCharts/QLegend>

#include <QGraphicsLayout>
#include <QGraphicsLineItem>
#include <QGraphicsSimpleTextItem>
#include <QPen>

#include <algorithm>
#include <vector>

namespace heavelab::ui::charts {

double legendRowsBottom(const QLegend& legend) {
    double bottom = 0;
    std::vector<const QGraphicsItem*> todo{&legend};
    while (!todo.empty()) {
        const QGraphicsItem* it = todo.back();
        todo.pop_back();
        if (!it->isVisible()) continue;
        const QList<QGraphicsItem*> children = it->childItems();
        if (children.isEmpty() && !it->boundingRect().isEmpty())
            bottom = std::max(bottom, it->mapRectToItem(&legend, it->boundingRect()).bottom() + legend.geometry().top());
        todo.insert(todo.end(), children.begin(), children.end());
    }
    return bottom;
}

void setFixedPlotArea(QChart* chart, const QSizeF& size, const QRectF& area) {
    chart->resize(size);
    chart->setPlotArea(QRectF());
    chart->layout()->activate();
    chart->setPlotArea(area);
    chart->layout()->invalidate();
    chart->layout()->activate();
}

void VerticalMarkers::place(const std::vector<std::pair<double, QString>>& markers,
                            const std::function<double(double)>& xOf, const QRectF& area, double lo,
                            double hi, bool labels, int labelRows, int firstRow) {
    while (items_.size() < markers.size()) {
        auto* line = new QGraphicsLineItem(chart_);
        QPen pen(color_);
        pen.setStyle(style_);
        line->setPen(pen);
        line->setZValue(z_);
        auto* text = new QGraphicsSimpleTextItem(chart_);
        QFont f = text->font();
        f.setPointSizeF(7);
        text->setFont(f);
        text->setBrush(color_.darker(130));
        text->setZValue(z_ + 1);
        items_.emplace_back(line, text);
    }
    for (std::size_t i = 0; i < items_.size(); ++i) {
        auto [line, text] = items_[i];
        const bool show = i < markers.size() && markers[i].first >= lo && markers[i].first <= hi;
        line->setVisible(show);
        text->setVisible(show && labels && !markers[i].second.isEmpty());
        if (!show) continue;
        const double x = xOf(markers[i].first);
        line->setLine(x, area.top(), x, area.bottom());
        text->setText(markers[i].second);
        const int row = (firstRow + static_cast<int>(i)) % std::max(1, labelRows);
        text->setPos(x + 2, area.top() + 1 + 10.0 * static_cast<double>(row));
    }
}

}  // namespace heavelab::ui::charts
