// ChartView: the QChartView inside a ChartWidget; internal to ui/views/charts/. Antialiased,
// no scroll bars, no rubber band, the whole viewport redrawn each frame; it turns the mouse
// into the owner's signals in time: hover and leave, press / drag / release over the plot
// area, double-click, and the wheel (over the plot area only; elsewhere the wheel is the
// parent's, for scrolling).
// Thread: UI thread only.
#pragma once

#include <QtCharts/QChartView>

#include <functional>

namespace heavelab::ui {
class ChartWidget;
}

namespace heavelab::ui::charts {

class ChartView final : public QChartView {
public:
    ChartView(QChart* chart, ChartWidget* owner);
    std::function<void()> onResized;

protected:
    void resizeEvent(QResizeEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void leaveEvent(QEvent* e) override;

private:
    ChartWidget* owner_;
    bool dragging_ = false;
};

}  // namespace heavelab::ui::charts
