// PlotPanel: the stacked live charts of the run sharing one time axis. What each chart shows
// is a ChartConfig (trace_catalog.h): any signals of the trace catalog (picked per chart with
// its "Traces" button; two quantities at most, the second on the right axis) and a y mode
// (auto, fixed range, motion about the static position). The layout is saved with the window.
//
// Data path (UI thread only): the SimController's RunStore (the whole run, float32, from the
// record files) -> refresh QTimer (25 Hz ticks; draws only when something changed, and data-only
// changes once they scroll the picture by a pixel) -> one min/max pass per 2-px column over the
// visible rows -> sub-pixel Douglas-Peucker -> one replace() per series (ChartWidget, the Qt
// Charts adapter of charts/).
// Interaction: follow live (rolling window), or wheel = zoom time, drag = pan anywhere in the
// run, double-click = follow live again; hovering shows a cursor line and the sample values.
//
// This class wires the pieces of plot/ together (the run store is the data, ChartWidget the
// widget, TimeView the zoomer): time_view (visible range, follow, zoom, pan), refresh_pacer
// (when to draw), chart_refresh (decimation hand-off), plot_chart and y_axes (series and y
// modes), plot_markers, cursor_readout, traces_menu, layout_settings (QSettings).
#pragma once

#include <QWidget>

#include <memory>
#include <vector>

#include "ui/session/session_types.h"
#include "ui/views/plot/time_view.h"
#include "ui/views/trace_catalog.h"

class QPainter;
class QSettings;
class QToolButton;

namespace heavelab::ui {

class ChartWidget;
class RunStore;

class PlotPanel : public QWidget {
    Q_OBJECT
public:
    static constexpr int kRefreshIntervalMs = 40;
    static constexpr double kMaxViewSpan = TimeView::kMaxSpan;  // s: the widest view
    static constexpr double kMinViewSpan = TimeView::kMinSpan;  // s: the narrowest

    explicit PlotPanel(QWidget* parent = nullptr);
    ~PlotPanel() override;

    // The lanes' run stores (A first); lanes overlay on every chart, told apart by the dash
    // pattern (A solid, B dashed, C dotted) on top of the signal colours.
    void setStores(const std::vector<const RunStore*>& stores);
    void setStore(const RunStore* store) { setStores({store}); }
    int laneCount() const;
    void onBatch(const SimBatch& batch);  // after the store has taken it

    int chartCount() const;
    const ChartConfig& chartConfig(int chart) const;
    void setChartConfig(int chart, const ChartConfig& config);
    void resetLayout();
    void saveLayout(QSettings& s) const;
    void restoreLayout(QSettings& s);
    ChartWidget* chart(int i) const;
    QToolButton* optionsButton(int i) const;

    void setWindowSeconds(double seconds);  // rolling window, 10-600 s
    double windowSeconds() const;
    bool followLive() const;
    void setFollowLive(bool follow);
    void setView(double t0, double t1);    // leaves follow mode
    double viewStart() const;
    double viewEnd() const;
    void zoom(double factor, double anchorTime);
    void pan(double seconds);
    void showRunStart();  // the first window of the run (or of what the record still holds)

    // Decimates and replaces the series data now (what the refresh timer does when dirty).
    void refreshNow();
    // Draw every refresh tick for a short while (after a parameter edit).
    void drawPromptly();
    void repaintNow();                // synchronous repaint (benchmarks)
    int pointCount() const;           // line points handed to the series by the last refresh
    // Points of line `line` of chart `chart` as shown (display units); with lanes, the line of
    // trace i in lane l is i * laneCount() + l.
    QList<QPointF> seriesPoints(int chart, int line) const;
    QString cursorText() const;
    void setCursorTime(double t);
    void clearCursor();
    QString axisTitle(int chart, int axis) const;  // axis 0 = left y, 1 = right y, 2 = time
    // Paints the charts (vector output on SVG/PDF devices) into target.
    void renderCharts(QPainter& painter, const QRectF& target);
    QSize chartsSize() const;

signals:
    void followLiveChanged(bool follow);
    void layoutEdited();

protected:
    void showEvent(QShowEvent* e) override;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace heavelab::ui
