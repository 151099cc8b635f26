#include "ui/views/charts/chart_view.h"

#include <QMouseEvent>
#include <QResizeEvent>
#include <QWheelEvent>

#include "ui/views/charts/chart_widget.h"

namespace heavelab::ui::charts {

ChartView::ChartView(QChart* chart, ChartWidget* owner) : QChartView(chart), owner_(owner) {
    setRenderHint(QPainter::Antialiasing, true);
    setMouseTracking(true);
    setRubberBand(QChartView::NoRubberBand);
    setDragMode(QGraphicsView::NoDrag);
    setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
    // every frame redraws the chart: skip the painter save/restore and AA margins per item
    setOptimizationFlags(QGraphicsView::DontSavePainterState | QGraphicsView::DontAdjustForAntialiasing);
    setFrameShape(QFrame::NoFrame);
    setCursor(Qt::CrossCursor);
    setMinimumSize(200, 80);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
}

void ChartView::resizeEvent(QResizeEvent* e) {
    QChartView::resizeEvent(e);
    if (onResized) onResized();
}

void ChartView::mouseMoveEvent(QMouseEvent* e) {
    const QPointF p = e->position();
    if (dragging_) emit owner_->dragged(p.x());
    if (owner_->plotArea().contains(p)) emit owner_->hovered(owner_->timeAtX(p.x()));
    else emit owner_->left();
}

void ChartView::mousePressEvent(QMouseEvent* e) {
    if (e->button() == Qt::LeftButton && owner_->plotArea().contains(e->position())) {
        dragging_ = true;
        emit owner_->pressed(e->position().x());
    } else {
        QChartView::mousePressEvent(e);
    }
}

void ChartView::mouseReleaseEvent(QMouseEvent* e) {
    if (dragging_) emit owner_->released();
    dragging_ = false;
    QChartView::mouseReleaseEvent(e);
}

void ChartView::mouseDoubleClickEvent(QMouseEvent* e) {
    if (owner_->plotArea().contains(e->position())) emit owner_->doubleClicked();
    else QChartView::mouseDoubleClickEvent(e);
}

void ChartView::wheelEvent(QWheelEvent* e) {
    if (!owner_->plotArea().contains(e->position())) {
        e->ignore();
        return;
    }
    emit owner_->wheeled(owner_->timeAtX(e->position().x()), e->angleDelta().y() / 120.0);
    e->accept();
}

void ChartView::leaveEvent(QEvent* e) {
    emit owner_->left();
    QChartView::leaveEvent(e);
}

}  // namespace heavelab::ui::charts
