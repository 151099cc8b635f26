#include "ui/plot_panel.h"

#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <QElapsedTimer>
#include <QGraphicsLayout>
#include <QGraphicsLineItem>
#include <QLabel>
#include <QMouseEvent>
#include <QPainter>
#include <QResizeEvent>
#include <QTimer>
#include <QVBoxLayout>
#include <QWheelEvent>

#include <algorithm>
#include <array>
#include <type_traits>
#include <cmath>

#include "ui/axis_scaler.h"
#include "ui/decimator.h"
#include "ui/history_buffer.h"

namespace heavelab::ui {
namespace {

constexpr double kMinViewSpan = 0.05;  // s: 10 samples
// min/max bucket width and simplification tolerance, in pixels: a 2 px column keeps every
// visible extreme, 0.3 px is below what antialiased lines can show
constexpr double kBucketPx = 2.0;
constexpr double kSimplifyTolerancePx = 0.3;
constexpr double kPenWidth = 1.2;
// Adaptive frame rate: a data-only change is drawn once it moves the picture by >= 1 px (at 1x
// with a 60 s window that is ~12 Hz, at 10x and faster every tick); view changes, resets and
// the period after a parameter edit are drawn at the next tick.
constexpr double kMinScrollPx = 1.0;
constexpr qint64 kPromptPeriodMs = 150;
// Fixed plot-area margins: identical left/right edges on all four charts keep the shared time
// axis aligned, and a fixed layout avoids relayout jitter when tick labels change width.
constexpr int kLeftMargin = 78;
constexpr int kRightMargin = 78;
constexpr int kTopMargin = 26;
constexpr int kBottomMargin = 8;
constexpr int kBottomMarginAxis = 44;  // bottom chart: time labels + title

struct TraceDef {
    const char* name;
    double PlotSample::*field;
    double scale;  // SI -> display
    int chart;
    int axis;      // 0 left, 1 right
    QColor color;
};

const std::array<TraceDef, 8>& traceDefs() {
    static const std::array<TraceDef, 8> defs{{
        {"vessel heave x1", &PlotSample::heave, 1.0, 0, 0, QColor(31, 119, 180)},
        {"compensator x7", &PlotSample::comp, 1.0, 0, 0, QColor(255, 127, 14)},
        {"travelling block x9", &PlotSample::block, 1.0, 0, 0, QColor(44, 160, 44)},
        {"bit x_b", &PlotSample::bit, 1.0, 0, 0, QColor(214, 39, 40)},
        {"stroke x7 \u2212 x1", &PlotSample::stroke, 1.0, 1, 0, QColor(31, 119, 180)},
        {"actuator force F_act", &PlotSample::actForce, 1e-3, 1, 1, QColor(148, 103, 189)},
        {"bit load F_c (weight on bit)", &PlotSample::bitLoad, 1e-3, 2, 0, QColor(192, 57, 43)},
        {"wire-rope load T2", &PlotSample::ropeLoad, 1e-3, 3, 0, QColor(44, 62, 80)},
    }};
    return defs;
}

struct AxisDef {
    const char* title;
    double minSpan;  // smallest displayed span, display units
};
// [chart][axis]; empty title = no such axis
const AxisDef kAxisDefs[PlotPanel::kChartCount][2] = {
    {{"Displacement [m]", 0.004}, {"", 0}},
    {{"Stroke x7 \u2212 x1 [m]", 0.004}, {"Actuator force [kN]", 1.0}},
    {{"Bit load [kN]", 0.5}, {"", 0}},
    {{"Wire-rope load [kN]", 1.0}, {"", 0}},
};
const char* const kTimeTitle = "Simulated time t [s]";

QString labelFormat(int decimals) { return QStringLiteral("%.%1f").arg(decimals); }

class LiveChartView;

}  // namespace

struct PlotPanel::Impl {
    struct ChartBox {
        LiveChartView* view = nullptr;
        QChart* chart = nullptr;  // owned by the view (its scene)
        QValueAxis* x = nullptr;
        std::array<QCategoryAxis*, 2> y{};  // category axis: labels we format ourselves
        std::array<AxisScaler, 2> scaler{AxisScaler(1e-3), AxisScaler(1e-3)};
        QGraphicsLineItem* cursor = nullptr;
        QLineSeries* anchor = nullptr;  // a series for value <-> position mapping
        bool bottom = false;
    };
    struct Trace {
        QLineSeries* series = nullptr;
        int chart = 0;
        int axis = 0;
    };

    explicit Impl(PlotPanel* owner) : q(owner) {}
    void build();
    void refresh();
    void markDirty() { dirty = viewDirty = true; }
    void markData() { dirty = true; }
    void tick();
    void viewRange(double& a, double& b) const;
    void updateXAxes(double a, double b);
    void updateYAxes();
    void updateMarkers(double a, double b);
    void updateCursor();
    double plotWidth() const;
    // mouse input from a chart view (position in chart coordinates)
    double timeAt(int chart, const QPointF& chartPos) const;
    void hover(int chart, const QPointF& chartPos);
    void press(int chart, const QPointF& chartPos);
    void drag(int chart, const QPointF& chartPos);
    void release() { dragging = false; }
    void wheel(int chart, const QPointF& chartPos, double steps);
    void leave();
    void setView(double a, double b);

    PlotPanel* q;
    HistoryBuffer history;
    std::array<ChartBox, kChartCount> charts;
    std::vector<Trace> traces;
    std::vector<DecimationField> fields;
    std::vector<QList<QPointF>> points;
    std::vector<FieldRange> ranges;
    QScatterSeries* reversals = nullptr;
    QScatterSeries* liftOffs = nullptr;
    QWidget* chartBox = nullptr;
    QLabel* readout = nullptr;
    QTimer timer;
    QElapsedTimer wall;

    bool dirty = true;       // something to draw
    bool viewDirty = true;   // more than appended data changed: draw at the next tick
    double drawnLast = 0;    // history().lastTime() at the last refresh
    qint64 promptUntil = 0;  // wall ms until which every tick draws (after edits)
    bool follow = true;
    double window = 60;
    double t0 = 0, t1 = 60;  // view when not following
    std::uint64_t runId = 0;
    int lastPoints = 0;
    bool profile = qEnvironmentVariableIsSet("HEAVELAB_PROFILE_CHARTS");  // timings on stderr
    double lastXStep = -1;

    enum class CursorMode { kNone, kPixel, kTime } cursorMode = CursorMode::kNone;
    int cursorChart = 0;
    double cursorX = 0;  // chart x coordinate (kPixel)
    double cursorT = 0;  // simulated time (kTime, and the resolved time in kPixel)

    bool dragging = false;
    double dragX = 0, dragT0 = 0, dragT1 = 0;
};

namespace {

class LiveChartView final : public QChartView {
public:
    LiveChartView(QChart* chart, PlotPanel::Impl* owner, int index, bool bottom)
        : QChartView(chart), owner_(owner), index_(index), bottom_(bottom) {
        setRenderHint(QPainter::Antialiasing, true);
        setMouseTracking(true);
        setRubberBand(QChartView::NoRubberBand);
        setDragMode(QGraphicsView::NoDrag);
        setViewportUpdateMode(QGraphicsView::FullViewportUpdate);
        setFrameShape(QFrame::NoFrame);
        setMinimumHeight(110);
        setCursor(Qt::CrossCursor);
    }

protected:
    void resizeEvent(QResizeEvent* e) override {
        QChartView::resizeEvent(e);
        const QSizeF s = e->size();
        const double bottom = bottom_ ? kBottomMarginAxis : kBottomMargin;
        chart()->setPlotArea(QRectF(kLeftMargin, kTopMargin,
                                    std::max(10.0, s.width() - kLeftMargin - kRightMargin),
                                    std::max(10.0, s.height() - kTopMargin - bottom)));
        owner_->markDirty();
    }
    void mouseMoveEvent(QMouseEvent* e) override {
        const QPointF p = chartPos(e->position());
        if (owner_->dragging) owner_->drag(index_, p);
        owner_->hover(index_, p);
    }
    void mousePressEvent(QMouseEvent* e) override {
        if (e->button() == Qt::LeftButton && chart()->plotArea().contains(chartPos(e->position())))
            owner_->press(index_, chartPos(e->position()));
        else
            QChartView::mousePressEvent(e);  // legend clicks
    }
    void mouseReleaseEvent(QMouseEvent* e) override {
        owner_->release();
        QChartView::mouseReleaseEvent(e);
    }
    void mouseDoubleClickEvent(QMouseEvent* e) override {
        if (chart()->plotArea().contains(chartPos(e->position()))) owner_->q->setFollowLive(true);
        else QChartView::mouseDoubleClickEvent(e);
    }
    void wheelEvent(QWheelEvent* e) override {
        owner_->wheel(index_, chartPos(e->position()), e->angleDelta().y() / 120.0);
        e->accept();
    }
    void leaveEvent(QEvent* e) override {
        owner_->leave();
        QChartView::leaveEvent(e);
    }

private:
    QPointF chartPos(const QPointF& viewPos) const {
        return chart()->mapFromScene(mapToScene(viewPos.toPoint()));
    }
    PlotPanel::Impl* owner_;
    int index_;
    bool bottom_;
};

template <typename Axis>
Axis* makeAxis(const QString& title, bool labels, bool grid) {
    auto* a = new Axis;
    QFont tf = a->titleFont();
    tf.setPointSizeF(8.5);
    tf.setBold(false);
    a->setTitleFont(tf);
    QFont lf = a->labelsFont();
    lf.setPointSizeF(8);
    a->setLabelsFont(lf);
    a->setTitleText(title);
    a->setTitleVisible(!title.isEmpty());
    a->setLabelsVisible(labels);
    a->setGridLineVisible(grid);
    // the fixed plot-area margins leave room for every label; never elide them to "..."
    a->setTruncateLabels(false);
    a->setMinorGridLineVisible(false);
    if constexpr (std::is_same_v<Axis, QCategoryAxis>) {
        a->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    } else {
        a->setTickType(QValueAxis::TicksDynamic);
        a->setTickAnchor(0.0);
    }
    return a;
}

// Ticks at lo + i*step, labelled exactly (Qt's own tick labels accumulate rounding and print
// "-0.0" for zero).
void setNiceAxis(QCategoryAxis* axis, const NiceRange& r) {
    for (const QString& label : axis->categoriesLabels()) axis->remove(label);
    const int n = static_cast<int>(std::lround((r.hi - r.lo) / r.step));
    const int decimals = decimalsForStep(r.step);
    axis->setStartValue(r.lo - r.step);
    for (int i = 0; i <= n; ++i) {
        double v = r.lo + i * r.step;
        if (std::abs(v) < 1e-9 * r.step) v = 0.0;
        axis->append(QString::number(v, 'f', decimals), v);
    }
    axis->setRange(r.lo, r.hi);
}

}  // namespace

void PlotPanel::Impl::build() {
    auto* outer = new QVBoxLayout(q);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->setSpacing(2);
    chartBox = new QWidget(q);
    auto* col = new QVBoxLayout(chartBox);
    col->setContentsMargins(0, 0, 0, 0);
    col->setSpacing(0);

    for (int c = 0; c < kChartCount; ++c) {
        ChartBox& b = charts[static_cast<std::size_t>(c)];
        b.bottom = (c == kChartCount - 1);
        b.chart = new QChart;
        b.chart->setAnimationOptions(QChart::NoAnimation);
        b.chart->setBackgroundRoundness(0);
        // the theme's gradient background costs ~1 ms per chart and frame: plain white instead
        b.chart->setBackgroundBrush(QBrush(Qt::white));
        b.chart->setBackgroundPen(Qt::NoPen);
        b.chart->setDropShadowEnabled(false);
        b.chart->setMargins(QMargins(0, 0, 0, 0));
        b.chart->layout()->setContentsMargins(0, 0, 0, 0);
        QLegend* legend = b.chart->legend();
        legend->setAlignment(Qt::AlignTop);
        QFont lf = legend->font();
        lf.setPointSizeF(8.5);
        legend->setFont(lf);
        legend->setMarkerShape(QLegend::MarkerShapeFromSeries);


        b.x = makeAxis<QValueAxis>(b.bottom ? QString::fromUtf8(kTimeTitle) : QString(), b.bottom, true);
        b.chart->addAxis(b.x, Qt::AlignBottom);
        for (int a = 0; a < 2; ++a) {
            const AxisDef& def = kAxisDefs[c][a];
            if (def.title[0] == '\0') continue;
            b.y[static_cast<std::size_t>(a)] = makeAxis<QCategoryAxis>(QString::fromUtf8(def.title), true, a == 0);
            b.chart->addAxis(b.y[static_cast<std::size_t>(a)], a == 0 ? Qt::AlignLeft : Qt::AlignRight);
            b.scaler[static_cast<std::size_t>(a)] = AxisScaler(def.minSpan);
        }
        b.view = new LiveChartView(b.chart, this, c, b.bottom);
        col->addWidget(b.view, b.bottom ? 6 : 5);  // the bottom chart also carries the time axis
    }

    for (const TraceDef& def : traceDefs()) {
        ChartBox& b = charts[static_cast<std::size_t>(def.chart)];
        auto* s = new QLineSeries;
        s->setName(QString::fromUtf8(def.name));
        QPen pen(def.color);
        pen.setWidthF(kPenWidth);
        s->setPen(pen);
        b.chart->addSeries(s);
        s->attachAxis(b.x);
        s->attachAxis(b.y[static_cast<std::size_t>(def.axis)]);
        if (b.anchor == nullptr) b.anchor = s;
        traces.push_back({s, def.chart, def.axis});
        fields.push_back({def.field, def.scale});
    }
    if (auto* y = charts[1].y[1]) {
        y->setLinePenColor(traceDefs()[5].color);
        y->setLabelsColor(traceDefs()[5].color.darker(120));
    }

    auto scatter = [this](int c, const QString& name, QColor color,
                          QScatterSeries::MarkerShape shape, double size) {
        ChartBox& b = charts[static_cast<std::size_t>(c)];
        auto* s = new QScatterSeries;
        s->setName(name);
        s->setMarkerShape(shape);
        s->setMarkerSize(size);
        s->setColor(color);
        s->setBorderColor(color.darker(140));
        b.chart->addSeries(s);
        s->attachAxis(b.x);
        s->attachAxis(b.y[0]);
        return s;
    };
    reversals = scatter(1, QStringLiteral("stroke reversal"), QColor(20, 20, 20),
                        QScatterSeries::MarkerShapeCircle, 6.0);
    liftOffs = scatter(2, QStringLiteral("bit lift-off"), QColor(255, 140, 0),
                       QScatterSeries::MarkerShapeTriangle, 9.0);

    for (ChartBox& b : charts) {
        // clicking a legend entry hides/shows its series (the y-axis then rescales)
        for (QLegendMarker* m : b.chart->legend()->markers()) {
            QObject::connect(m, &QLegendMarker::clicked, q, [this, m] {
                QAbstractSeries* s = m->series();
                s->setVisible(!s->isVisible());
                m->setVisible(true);
                // a hidden series is not refreshed; empty it so axis changes need not re-map it
                if (auto* xy = qobject_cast<QXYSeries*>(s); xy != nullptr && !s->isVisible()) xy->clear();
                QColor c = m->labelBrush().color();
                c.setAlphaF(s->isVisible() ? 1.0f : 0.4f);
                m->setLabelBrush(c);
                for (ChartBox& cb : charts)
                    for (auto& sc : cb.scaler) sc.reset();
                markDirty();
            });
        }
        b.cursor = new QGraphicsLineItem(b.chart);
        QPen pen(QColor(90, 90, 90));
        pen.setStyle(Qt::DashLine);
        pen.setWidth(1);
        b.cursor->setPen(pen);
        b.cursor->setZValue(100);
        b.cursor->hide();
    }

    readout = new QLabel(q);
    readout->setTextFormat(Qt::PlainText);
    readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QFont mono(QStringLiteral("Monospace"));
    mono.setStyleHint(QFont::TypeWriter);
    mono.setPointSizeF(8.5);
    readout->setFont(mono);
    readout->setContentsMargins(8, 2, 8, 2);
    readout->setMinimumWidth(100);

    outer->addWidget(chartBox, 1);
    outer->addWidget(readout, 0);

    wall.start();
    timer.setInterval(kRefreshIntervalMs);
    QObject::connect(&timer, &QTimer::timeout, q, [this] { tick(); });
    timer.start();
    updateCursor();
}

double PlotPanel::Impl::plotWidth() const {
    const double w = charts[0].chart->plotArea().width();
    return w > 20 ? w : 800.0;
}

void PlotPanel::Impl::viewRange(double& a, double& b) const {
    if (follow) {
        b = std::max(history.lastTime(), window);
        a = b - window;
    } else {
        a = t0;
        b = t1;
    }
}

void PlotPanel::Impl::tick() {
    if (!dirty || !q->isVisible()) return;
    if (!viewDirty && follow && wall.elapsed() >= promptUntil) {
        double a = 0, b = 0;
        viewRange(a, b);
        const double px = (history.lastTime() - drawnLast) * plotWidth() / (b - a);
        if (px < kMinScrollPx) return;
    }
    refresh();
}

void PlotPanel::Impl::refresh() {
    dirty = viewDirty = false;
    drawnLast = history.lastTime();
    double a = 0, b = 0;
    viewRange(a, b);
    const double bucket = kBucketPx * (b - a) / plotWidth();

    std::size_t i0 = history.lowerBound(a);
    std::size_t i1 = history.lowerBound(b);
    if (i0 > 0) --i0;                  // one sample either side: lines reach the edges
    if (i1 < history.size()) ++i1;
    QElapsedTimer prof;
    prof.start();
    decimateMinMax(history, i0, i1, bucket, a, b, fields, points, ranges);
    const qint64 tDec = prof.nsecsElapsed();
    // Axes before data: the simplification needs the pixel scale of the final ranges. Qt
    // Charts re-maps (and re-strokes) every attached series on each axis change, so empty the
    // series first: the axis changes are then free and each series is mapped once, by replace().
    for (const Trace& tr : traces)
        if (tr.series->isVisible()) tr.series->clear();
    updateXAxes(a, b);
    updateYAxes();
    const qint64 tAxes = prof.nsecsElapsed();

    lastPoints = 0;
    const double sx = plotWidth() / (b - a);
    for (std::size_t i = 0; i < traces.size(); ++i) {
        const Trace& tr = traces[i];
        if (!tr.series->isVisible()) continue;
        const ChartBox& cb = charts[static_cast<std::size_t>(tr.chart)];
        const QCategoryAxis* y = cb.y[static_cast<std::size_t>(tr.axis)];
        const double sy = cb.chart->plotArea().height() / std::max(1e-12, y->max() - y->min());
        simplifyPolyline(points[i], sx, sy, kSimplifyTolerancePx);
        tr.series->replace(points[i]);  // one replace per series and refresh
        lastPoints += static_cast<int>(points[i].size());
    }
    const qint64 tRep = prof.nsecsElapsed();
    updateMarkers(a, b);
    updateCursor();
    if (profile)
        qInfo("refresh: decimate %.2f ms, axes %.2f ms, simplify+replace %.2f ms (%d points), "
              "markers+cursor %.2f ms",
              static_cast<double>(tDec) * 1e-6, static_cast<double>(tAxes - tDec) * 1e-6,
              static_cast<double>(tRep - tAxes) * 1e-6, lastPoints,
              static_cast<double>(prof.nsecsElapsed() - tRep) * 1e-6);
}

void PlotPanel::Impl::updateXAxes(double a, double b) {
    const NiceRange nr = niceRange(a, b, 10, 0.0);
    for (ChartBox& c : charts) {
        c.x->setRange(a, b);
        if (nr.step != lastXStep) {
            c.x->setTickInterval(nr.step);
            c.x->setLabelFormat(labelFormat(decimalsForStep(nr.step)));
        }
    }
    lastXStep = nr.step;
}

void PlotPanel::Impl::updateYAxes() {
    const double now = static_cast<double>(wall.elapsed()) * 1e-3;
    for (std::size_t c = 0; c < charts.size(); ++c) {
        for (std::size_t a = 0; a < 2; ++a) {
            QCategoryAxis* axis = charts[c].y[a];
            if (axis == nullptr) continue;
            FieldRange r;
            for (std::size_t i = 0; i < traces.size(); ++i) {
                if (traces[i].chart != static_cast<int>(c) || traces[i].axis != static_cast<int>(a) ||
                    !traces[i].series->isVisible() || !ranges[i].valid)
                    continue;
                if (!r.valid) r = ranges[i];
                else { r.min = std::min(r.min, ranges[i].min); r.max = std::max(r.max, ranges[i].max); }
            }
            if (c == 2 && a == 0 && liftOffs->isVisible() && liftOffs->count() > 0 && r.valid)
                r.min = std::min(r.min, 0.0);  // keep the lift-off markers on the axis
            if (!r.valid) continue;
            AxisScaler& s = charts[c].scaler[a];
            if (s.update(r.min, r.max, now)) setNiceAxis(axis, s.range());
        }
    }
}

void PlotPanel::Impl::updateMarkers(double a, double b) {
    QList<QPointF> rev, lift;
    const auto& ms = history.markers();
    auto it = std::lower_bound(ms.begin(), ms.end(), a,
                               [](const Marker& m, double t) { return m.t < t; });
    for (; it != ms.end() && it->t <= b; ++it) {
        if (it->kind == MarkerKind::kStrokeReversal) rev.append(QPointF(it->t, it->value));
        else lift.append(QPointF(it->t, it->value * 1e-3));
    }
    if (reversals->isVisible()) reversals->replace(rev);
    if (liftOffs->isVisible()) liftOffs->replace(lift);
}

double PlotPanel::Impl::timeAt(int chart, const QPointF& chartPos) const {
    const ChartBox& b = charts[static_cast<std::size_t>(chart)];
    return b.chart->mapToValue(chartPos, b.anchor).x();
}

void PlotPanel::Impl::updateCursor() {
    if (cursorMode == CursorMode::kPixel) cursorT = timeAt(cursorChart, QPointF(cursorX, 0));
    const bool show = cursorMode != CursorMode::kNone && !history.empty();
    double a = 0, b = 0;
    viewRange(a, b);
    const bool inView = show && cursorT >= a && cursorT <= b;
    for (ChartBox& c : charts) {
        if (!inView) {
            c.cursor->hide();
            continue;
        }
        const QRectF area = c.chart->plotArea();
        const double x = c.chart->mapToPosition(QPointF(cursorT, 0), c.anchor).x();
        c.cursor->setLine(x, area.top(), x, area.bottom());
        c.cursor->show();
    }
    if (!show) {
        readout->setText(QStringLiteral(
            "Hover a chart to read exact values \u00b7 wheel: zoom time \u00b7 drag: pan into the "
            "past \u00b7 double-click: follow live \u00b7 click a legend entry: hide/show"));
        return;
    }
    const std::size_t i = history.nearest(cursorT);
    const PlotSample& s = history.at(i);
    readout->setText(
        QStringLiteral("t = %1 s | x1 %2 m  x7 %3 m  x9 %4 m  x_b %5 m | stroke %6 m  F_act %7 kN"
                       " | bit load %8 kN | rope load %9 kN")
            .arg(s.t, 0, 'f', 3)
            .arg(s.heave, 0, 'f', 4)
            .arg(s.comp, 0, 'f', 4)
            .arg(s.block, 0, 'f', 4)
            .arg(s.bit, 0, 'f', 4)
            .arg(s.stroke, 0, 'f', 4)
            .arg(s.actForce * 1e-3, 0, 'f', 2)
            .arg(s.bitLoad * 1e-3, 0, 'f', 3)
            .arg(s.ropeLoad * 1e-3, 0, 'f', 2));
}

void PlotPanel::Impl::hover(int chart, const QPointF& chartPos) {
    const QRectF area = charts[static_cast<std::size_t>(chart)].chart->plotArea();
    if (!area.contains(chartPos)) {
        leave();
        return;
    }
    cursorMode = CursorMode::kPixel;
    cursorChart = chart;
    cursorX = chartPos.x();
    updateCursor();
}

void PlotPanel::Impl::leave() {
    if (cursorMode == CursorMode::kPixel) cursorMode = CursorMode::kNone;
    updateCursor();
}

void PlotPanel::Impl::press(int chart, const QPointF& chartPos) {
    dragging = true;
    dragX = chartPos.x();
    (void)chart;
    viewRange(dragT0, dragT1);
}

void PlotPanel::Impl::drag(int chart, const QPointF& chartPos) {
    (void)chart;
    const double dt = -(chartPos.x() - dragX) / plotWidth() * (dragT1 - dragT0);
    setView(dragT0 + dt, dragT1 + dt);
}

void PlotPanel::Impl::wheel(int chart, const QPointF& chartPos, double steps) {
    if (steps == 0) return;
    q->zoom(std::pow(0.8, steps), timeAt(chart, chartPos));
}

void PlotPanel::Impl::setView(double a, double b) {
    const bool wasFollowing = follow;
    follow = false;
    t0 = a;
    t1 = b;
    markDirty();
    if (wasFollowing) emit q->followLiveChanged(false);
}

// ---- PlotPanel

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>(this)) {
    d_->build();
}

PlotPanel::~PlotPanel() = default;

void PlotPanel::appendBatch(const SimBatch& batch) {
    if (batch.runId != d_->runId) {
        // a new run (reset, scenario, re-balancing edit): its history starts at t = 0
        d_->runId = batch.runId;
        clear();
        setFollowLive(true);
    }
    d_->history.append(batch.samples);
    d_->history.appendMarkers(batch.markers);
    d_->markData();
    // right after an edit: draw its first samples now instead of at the next tick
    if (d_->wall.elapsed() < d_->promptUntil && isVisible()) d_->refresh();
}

void PlotPanel::clear() {
    d_->history.clear();
    for (auto& c : d_->charts)
        for (auto& s : c.scaler) s.reset();
    d_->markDirty();
}

const HistoryBuffer& PlotPanel::history() const { return d_->history; }

void PlotPanel::setWindowSeconds(double seconds) {
    d_->window = std::clamp(seconds, 10.0, d_->history.span());
    d_->markDirty();
}

double PlotPanel::windowSeconds() const { return d_->window; }
bool PlotPanel::followLive() const { return d_->follow; }

void PlotPanel::setFollowLive(bool follow) {
    if (follow == d_->follow) return;
    if (!follow) {
        double a = 0, b = 0;
        d_->viewRange(a, b);
        d_->t0 = a;
        d_->t1 = b;
    }
    d_->follow = follow;
    d_->markDirty();
    emit followLiveChanged(follow);
}

void PlotPanel::setView(double t0, double t1) {
    if (t1 < t0) std::swap(t0, t1);
    if (t1 - t0 < kMinViewSpan) t1 = t0 + kMinViewSpan;
    d_->setView(t0, t1);
}

double PlotPanel::viewStart() const {
    double a = 0, b = 0;
    d_->viewRange(a, b);
    return a;
}

double PlotPanel::viewEnd() const {
    double a = 0, b = 0;
    d_->viewRange(a, b);
    return b;
}

void PlotPanel::zoom(double factor, double anchorTime) {
    double a = 0, b = 0;
    d_->viewRange(a, b);
    const double span = std::clamp((b - a) * factor, kMinViewSpan, d_->history.span());
    const double f = span / (b - a);
    const double anchor = std::clamp(anchorTime, a, b);
    setView(anchor - (anchor - a) * f, anchor + (b - anchor) * f);
}

void PlotPanel::pan(double seconds) { setView(viewStart() + seconds, viewEnd() + seconds); }

void PlotPanel::refreshNow() { d_->refresh(); }

void PlotPanel::drawPromptly() {
    d_->promptUntil = d_->wall.elapsed() + kPromptPeriodMs;
    d_->viewDirty = true;
}

void PlotPanel::repaintNow() {
    for (auto& c : d_->charts) c.view->viewport()->repaint();
}

int PlotPanel::pointCount() const { return d_->lastPoints; }

QList<QPointF> PlotPanel::seriesPoints(int series) const {
    if (series < 0 || series >= static_cast<int>(d_->traces.size())) return {};
    return d_->traces[static_cast<std::size_t>(series)].series->points();
}
QString PlotPanel::cursorText() const { return d_->readout->text(); }

void PlotPanel::setCursorTime(double t) {
    d_->cursorMode = Impl::CursorMode::kTime;
    d_->cursorT = t;
    d_->updateCursor();
}

void PlotPanel::clearCursor() {
    d_->cursorMode = Impl::CursorMode::kNone;
    d_->updateCursor();
}

QString PlotPanel::axisTitle(int chart, int axis) const {
    if (chart < 0 || chart >= kChartCount) return {};
    const auto& b = d_->charts[static_cast<std::size_t>(chart)];
    if (axis == 2) return b.x->titleText();
    QCategoryAxis* y = (axis == 0 || axis == 1) ? b.y[static_cast<std::size_t>(axis)] : nullptr;
    return y != nullptr ? y->titleText() : QString();
}

QSize PlotPanel::chartsSize() const { return d_->chartBox->size(); }

void PlotPanel::renderCharts(QPainter& painter, const QRectF& target) {
    for (auto& c : d_->charts) c.cursor->hide();
    const QSizeF total = d_->chartBox->size();
    const double sx = target.width() / std::max(1.0, total.width());
    const double sy = target.height() / std::max(1.0, total.height());
    for (auto& c : d_->charts) {
        const QRect g = c.view->geometry();  // within chartBox
        const QRectF dst(target.left() + g.left() * sx, target.top() + g.top() * sy,
                         g.width() * sx, g.height() * sy);
        c.view->scene()->render(&painter, dst, c.view->sceneRect(), Qt::IgnoreAspectRatio);
    }
    d_->updateCursor();
}

void PlotPanel::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    d_->markDirty();
}

}  // namespace heavelab::ui
