// PlotPanel: four stacked live charts sharing one time axis (spec 12.1 signals):
//   1 displacements x1, x7, x9, x_b [m]   2 stroke x7 - x1 [m] + actuator force [kN] (right axis)
//   3 bit load [kN] (lift-offs marked)    4 wire-rope load [kN]
// Stroke reversals are marked on chart 2, bit lift-offs on chart 3.
//
// Data path (UI thread only; every object here is GUI-thread-only):
//   appendBatch() -> HistoryBuffer (bounded ring, 600 s at full rate)
//   refresh QTimer (25 Hz ticks; draws only when something changed, and data-only changes once
//   they scroll the picture by a pixel) -> one min/max pass per 2-px column over the visible
//   samples -> sub-pixel Douglas-Peucker -> one QXYSeries::replace() per series (never append()).
// Interaction: follow live (rolling window), or wheel = zoom time, drag = pan into the past,
// double-click = follow live again; hovering shows a cursor line and the exact sample values.
// The Qt Charts types stay in plot_panel.cpp (pimpl), so no other file includes <QtCharts>.
#pragma once

#include <QWidget>

#include <memory>

#include "ui/sim_types.h"

class QPainter;

namespace heavelab::ui {

class HistoryBuffer;

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kRefreshIntervalMs = 40;
    static constexpr int kChartCount = 4;

    explicit PlotPanel(QWidget* parent = nullptr);
    ~PlotPanel() override;

    void appendBatch(const SimBatch& batch);
    void clear();
    const HistoryBuffer& history() const;

    void setWindowSeconds(double seconds);  // rolling window, 10-600 s
    double windowSeconds() const;
    bool followLive() const;
    void setFollowLive(bool follow);
    void setView(double t0, double t1);    // leaves follow mode
    double viewStart() const;
    double viewEnd() const;
    void zoom(double factor, double anchorTime);
    void pan(double seconds);

    // Decimates and replaces the series data now (what the refresh timer does when dirty).
    void refreshNow();
    // Draw every refresh tick for a short while (after a parameter edit, so its effect shows
    // within ~100 ms even when the adaptive frame rate would wait for a full pixel of scroll).
    void drawPromptly();
    // Synchronous repaint of the chart viewports (benchmarks).
    void repaintNow();
    int pointCount() const;           // line points handed to the series by the last refresh
    // The points a line series currently shows (display units), series in legend order:
    // 0 x1, 1 x7, 2 x9, 3 x_b, 4 stroke, 5 F_act [kN], 6 bit load [kN], 7 rope load [kN].
    QList<QPointF> seriesPoints(int series) const;
    QString cursorText() const;       // the cursor read-out line
    void setCursorTime(double t);     // show the cursor at simulated time t (also for tests)
    void clearCursor();
    QString axisTitle(int chart, int axis) const;  // axis 0 = left y, 1 = right y, 2 = time
    // Paints the four charts (vector output on SVG/PDF devices) into target.
    void renderCharts(QPainter& painter, const QRectF& target);
    QSize chartsSize() const;

    struct Impl;  // opaque (Qt Charts objects); public only so plot_panel.cpp helpers can use it

signals:
    void followLiveChanged(bool follow);

protected:
    void showEvent(QShowEvent* e) override;

private:
    std::unique_ptr<Impl> d_;
};

}  // namespace heavelab::ui
