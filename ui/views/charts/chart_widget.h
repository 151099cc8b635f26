// ChartWidget: one time-series chart, on Qt Charts (deprecated upstream). Qt Charts is included
// only in ui/views/charts/ (this adapter, BodeChart and their internal pieces: chart_axes,
// chart_view, chart_overlays), so swapping it means rewriting that folder only. It knows nothing
// of signals or runs: it shows line series on a left and an optional right y axis over a time axis, scatter
// markers, labelled vertical event lines and a cursor line, and reports mouse input in time.
//
// Geometry: the plot area has fixed margins (identical on every chart, so stacked charts share
// one aligned time axis, and tick-label width changes never relayout). The plot area is set
// only after the chart itself has taken its new size (a queued relayout), because setting it
// inside the view's resize made one-step resizes (maximise/restore) keep the old axis and grid
// geometry while the series used the new one.
// Thread: UI thread only.
#pragma once

#include <QList>
#include <QPointF>
#include <QString>
#include <QWidget>

#include <memory>
#include <utility>
#include <vector>

#include "ui/views/axis_scaler.h"

class QPainter;

namespace heavelab::ui {

class ChartWidget : public QWidget {
    Q_OBJECT
public:
    static constexpr int kLeftMargin = 74;
    static constexpr int kRightMargin = 74;
    static constexpr int kTopMargin = 30;  // the legend row, and half a tick label
    static constexpr int kBottomMargin = 6;
    static constexpr int kBottomMarginAxis = 40;  // a chart that shows the time labels

    struct Line {
        QString name;
        QColor color;
        int axis = 0;  // 0 left, 1 right
        Qt::PenStyle style = Qt::SolidLine;
    };
    enum class Shape { kCircle, kTriangle };
    struct ScatterStyle {
        QString name;
        QColor color;
        Shape shape = Shape::kCircle;
        double size = 6;
        int axis = 0;
    };

    explicit ChartWidget(QWidget* parent = nullptr);
    ~ChartWidget() override;

    // Rebuilds the series (lines first, then scatters; indices in these orders).
    void setSeries(const std::vector<Line>& lines, const std::vector<ScatterStyle>& scatters);
    void setLinePoints(int line, const QList<QPointF>& points);
    QList<QPointF> linePoints(int line) const;
    void setScatterPoints(int scatter, const QList<QPointF>& points);
    int lineCount() const;

    void setTimeRange(double t0, double t1);
    void setTimeAxisLabels(bool visible, const QString& title);
    // A logarithmic horizontal axis (labels at 1-2-5 x 10^k; the range and the points' x must
    // then be positive, points at x <= 0 are not drawn), e.g. for a log-spaced sweep; false =
    // the linear one. Points, time range, cursor and hover stay in the caller's units.
    void setTimeAxisLog(bool log);
    bool timeAxisLog() const;
    // axis 0 left, 1 right; an axis without title is hidden.
    void setYAxis(int axis, const NiceRange& range, const QString& title);
    NiceRange yRange(int axis) const;
    QString axisTitle(int axis) const;  // 0 left, 1 right, 2 time

    QRectF plotArea() const;
    // The bottom of what the legend draws (its markers as laid out), in widget coordinates.
    double legendBottom() const;
    double timeAtX(double x) const;  // widget x -> time
    double xOfTime(double t) const;
    // Vertical labelled lines (edits, events) at these times.
    void setEventLines(const std::vector<std::pair<double, QString>>& lines);
    // Exercise events (scheduled events, faults triggered now): red lines with their labels.
    void setExerciseLines(const std::vector<std::pair<double, QString>>& lines);
    const std::vector<std::pair<double, QString>>& eventLines() const;     // as last set
    const std::vector<std::pair<double, QString>>& exerciseLines() const;
    void setCursorTime(double t);  // NaN hides
    void renderTo(QPainter& painter, const QRectF& target);
    // A small widget kept in the top-right corner (the chart's options button).
    void setCornerWidget(QWidget* w);
    void repaintNow();

signals:
    void hovered(double t);
    void left();
    void pressed(double x);
    void dragged(double x);
    void released();
    void wheeled(double t, double steps);
    void doubleClicked();
    void layoutChanged();  // the plot area moved (after a resize)

protected:
    void resizeEvent(QResizeEvent* e) override;

private:
    struct Impl;
    std::unique_ptr<Impl> d_;
};

}  // namespace heavelab::ui
