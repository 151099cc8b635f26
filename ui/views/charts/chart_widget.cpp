#include "ui/views/charts/chart_widget.h"

#include <QtCharts/QCategoryAxis>
#include <QtCharts/QChart>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QScatterSeries>
#include <QtCharts/QValueAxis>

#include <QFontMetricsF>
#include <QGraphicsLayout>
#include <QGraphicsLineItem>
#include <QPainter>
#include <QResizeEvent>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <vector>
#include <cmath>

#include "ui/views/charts/axis_ticks.h"
#include "ui/views/charts/chart_axes.h"
#include "ui/views/charts/chart_overlays.h"
#include "ui/views/charts/chart_view.h"

namespace heavelab::ui {
namespace {

constexpr double kPenWidth = 1.2;

}  // namespace

struct ChartWidget::Impl {
    QChart* chart = nullptr;
    charts::ChartView* view = nullptr;
    QValueAxis* x = nullptr;       // the horizontal axis: linear (time, most sweeps) ...
    QCategoryAxis* xLog = nullptr;  // ... or over log10(t) (log sweeps), whichever is attached
    bool logX = false;
    QAbstractAxis* xAxis() const { return logX ? static_cast<QAbstractAxis*>(xLog) : x; }
    // caller's t <-> the attached axis's value
    double toAxis(double t) const { return logX ? std::log10(t) : t; }
    double fromAxis(double v) const { return logX ? std::pow(10.0, v) : v; }
    QList<QPointF> toAxis(const QList<QPointF>& points) const {
        if (!logX) return points;
        QList<QPointF> out;
        out.reserve(points.size());
        for (const QPointF& p : points)
            if (p.x() > 0.0) out.append(QPointF(std::log10(p.x()), p.y()));
        return out;
    }
    std::array<QCategoryAxis*, 2> y{};
    std::array<NiceRange, 2> yRange{};
    QLineSeries* anchor = nullptr;  // invisible, always attached: value <-> position mapping
    std::vector<QLineSeries*> lines;
    std::vector<QScatterSeries*> scatters;
    QGraphicsLineItem* cursor = nullptr;
    double cursorT = std::nan("");
    std::vector<std::pair<double, QString>> events;
    std::unique_ptr<charts::VerticalMarkers> eventLines;
    std::vector<std::pair<double, QString>> exercise;  // scheduled events and faults
    std::unique_ptr<charts::VerticalMarkers> exerciseLines;
    bool timeLabels = false;
    QWidget* corner = nullptr;
    double t0 = 0, t1 = 1;
    double lastStep = -1;

    double legendExtra = 0;  // the legend's rows below its first: the plot area moves down by them
    QRectF wantedArea() const {
        const QSizeF s = view->size();
        const double bottom = timeLabels ? kBottomMarginAxis : kBottomMargin;
        const double top = kTopMargin + legendExtra;
        return {static_cast<double>(kLeftMargin), top, std::max(10.0, s.width() - kLeftMargin - kRightMargin),
                std::max(10.0, s.height() - top - bottom)};
    }
    double legendContentBottom() const { return charts::legendRowsBottom(*chart->legend()); }
    void placeOverlays() {
        const QRectF area = chart->plotArea();
        auto xOf = [&](double t) { return chart->mapToPosition(QPointF(toAxis(t), 0), anchor).x(); };
        if (std::isfinite(cursorT) && cursorT >= t0 && cursorT <= t1) {
            const double cx = xOf(cursorT);
            cursor->setLine(cx, area.top(), cx, area.bottom());
            cursor->show();
        } else {
            cursor->hide();
        }
        if (!eventLines) eventLines = std::make_unique<charts::VerticalMarkers>(chart, QColor(120, 40, 160), Qt::DashDotLine, 90);
        eventLines->place(events, xOf, area, t0, t1, true);
        // exercise events in red, solid, labels one row lower so they do not sit on the edits'
        if (!exerciseLines) exerciseLines = std::make_unique<charts::VerticalMarkers>(chart, QColor(200, 30, 30), Qt::SolidLine, 92);
        exerciseLines->place(exercise, xOf, area.adjusted(0, 10, 0, 0), t0, t1, true, 2);
    }
    // the time axis's step for [t0, t1] at its length now: labels never closer than kLabelGap widths
    double timeStep() const {
        const QFontMetricsF fm(x->labelsFont());
        return charts::ticksForAxis(t0, t1, wantedArea().width(), [&fm](double v, int decimals) {
                   return fm.horizontalAdvance(QString::number(v, 'f', decimals));
               }).step;
    }
    void setTimeStep(double step) {
        if (step == lastStep) return;
        x->setTickInterval(step);
        x->setLabelFormat(QStringLiteral("%.%1f").arg(decimalsForStep(step)));
        lastStep = step;
    }
    void updateTimeTicks() {
        if (!logX) setTimeStep(timeStep());
    }
    // Qt Charts makes a tick item per interval at once: a wide range never meets a fine step
    void setLinearRange() {
        const double step = timeStep();
        if (step > lastStep) setTimeStep(step);
        x->setRange(t0, t1);
        setTimeStep(step);
    }
    void relayout() {
        // the legend first: the rows Qt Charts wraps its markers into at this width push the
        // plot area down, so that they never run onto the plot
        if (corner != nullptr) corner->adjustSize();
        const double cornerW = corner != nullptr ? corner->width() + 4 : 0.0;
        const double legendW = view->width() - cornerW - 8;
        QLegend* legend = chart->legend();
        legend->setGeometry(QRectF(4, 0, legendW, 4.0 * kTopMargin));  // room for the rows, none clipped
        if (QGraphicsLayout* l = legend->layout()) l->activate();
        const double rowsBottom = std::ceil(legendContentBottom());
        legendExtra = std::max(0.0, rowsBottom + 4 - kTopMargin);
        const double legendH = std::max(kTopMargin - 10.0, rowsBottom + 2);
        const QRectF want = wantedArea();
        updateTimeTicks();
        // Qt Charts lays out background, legend and axes only when its current geometry equals
        // the fixed plot area; a new fixed area set while the chart still has the old one left
        // them at the old size. Back to automatic layout first, then the fixed area again.
        charts::setFixedPlotArea(chart, view->size(), want);
        // the legend is detached and placed here: the fixed layout does not move it reliably
        legend->setGeometry(QRectF(4, 0, legendW, legendH));
        if (corner != nullptr) corner->move(view->width() - corner->width() - 2, 1);
        legend->update();
        placeOverlays();
    }
};

ChartWidget::ChartWidget(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>()) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    d_->chart = new QChart;
    QChart* c = d_->chart;
    c->setAnimationOptions(QChart::NoAnimation);
    c->setBackgroundRoundness(0);
    // the theme's gradient background costs ~1 ms per chart and frame: plain white instead
    // no chart background item: the view paints white behind the chart, so the background can
    // never lag behind a resize (under X11 the chart's own background kept its first size)
    c->setBackgroundVisible(false);
    c->setDropShadowEnabled(false);
    c->setMargins(QMargins(0, 0, 0, 0));
    c->layout()->setContentsMargins(0, 0, 0, 0);
    QLegend* legend = c->legend();
    legend->setAlignment(Qt::AlignTop);
    QFont lf = legend->font();
    lf.setPointSizeF(7.5);
    legend->setFont(lf);
    legend->setMarkerShape(QLegend::MarkerShapeFromSeries);
    legend->detachFromChart();
    legend->setBackgroundVisible(false);

    d_->x = charts::makeValueAxis(true);
    d_->xLog = charts::makeCategoryAxis(true);
    d_->xLog->setParent(this);  // owned here while it is not the chart's
    c->addAxis(d_->x, Qt::AlignBottom);
    for (int a = 0; a < 2; ++a) {
        d_->y[static_cast<std::size_t>(a)] = charts::makeCategoryAxis(a == 0);
        c->addAxis(d_->y[static_cast<std::size_t>(a)], a == 0 ? Qt::AlignLeft : Qt::AlignRight);
    }
    d_->anchor = new QLineSeries;
    c->addSeries(d_->anchor);
    d_->anchor->attachAxis(d_->x);
    d_->anchor->attachAxis(d_->y[0]);
    c->legend()->markers(d_->anchor).value(0)->setVisible(false);

    d_->cursor = new QGraphicsLineItem(c);
    QPen pen(QColor(90, 90, 90));
    pen.setStyle(Qt::DashLine);
    d_->cursor->setPen(pen);
    d_->cursor->setZValue(100);
    d_->cursor->hide();

    d_->view = new charts::ChartView(c, this);
    d_->view->setBackgroundBrush(QBrush(Qt::white));
    d_->view->onResized = [this] {
        d_->relayout();
        // and once more after the chart's own posted layout request has run
        QTimer::singleShot(0, this, [this] {
            d_->relayout();
            emit layoutChanged();
        });
    };
    lay->addWidget(d_->view);
    setTimeAxisLabels(false, {});
    setYAxis(1, NiceRange{}, {});
}

ChartWidget::~ChartWidget() = default;

void ChartWidget::resizeEvent(QResizeEvent* e) { QWidget::resizeEvent(e); }

void ChartWidget::setCornerWidget(QWidget* w) {
    d_->corner = w;
    w->setParent(this);
    w->raise();
    d_->relayout();
}

void ChartWidget::setSeries(const std::vector<Line>& lines, const std::vector<ScatterStyle>& scatters) {
    for (QLineSeries* s : d_->lines) {
        d_->chart->removeSeries(s);
        delete s;
    }
    for (QScatterSeries* s : d_->scatters) {
        d_->chart->removeSeries(s);
        delete s;
    }
    d_->lines.clear();
    d_->scatters.clear();
    for (const Line& l : lines) {
        auto* s = new QLineSeries;
        s->setName(l.name);
        QPen pen(l.color);
        pen.setWidthF(kPenWidth);
        pen.setStyle(l.style);
        s->setPen(pen);
        d_->chart->addSeries(s);
        s->attachAxis(d_->xAxis());
        s->attachAxis(d_->y[l.axis == 1 ? 1 : 0]);
        d_->lines.push_back(s);
    }
    for (const ScatterStyle& st : scatters) {
        auto* s = new QScatterSeries;
        s->setName(st.name);
        s->setMarkerShape(st.shape == Shape::kCircle ? QScatterSeries::MarkerShapeCircle
                                                     : QScatterSeries::MarkerShapeTriangle);
        s->setMarkerSize(st.size);
        s->setColor(st.color);
        s->setBorderColor(st.color.darker(140));
        d_->chart->addSeries(s);
        s->attachAxis(d_->xAxis());
        s->attachAxis(d_->y[st.axis == 1 ? 1 : 0]);
        d_->scatters.push_back(s);
    }
    d_->relayout();  // the legend's rows follow its markers
}

void ChartWidget::setLinePoints(int line, const QList<QPointF>& points) {
    if (line >= 0 && line < static_cast<int>(d_->lines.size()))
        d_->lines[static_cast<std::size_t>(line)]->replace(d_->toAxis(points));  // one replace per refresh
}

QList<QPointF> ChartWidget::linePoints(int line) const {
    if (line < 0 || line >= static_cast<int>(d_->lines.size())) return {};
    QList<QPointF> pts = d_->lines[static_cast<std::size_t>(line)]->points();
    if (d_->logX)
        for (QPointF& p : pts) p.setX(d_->fromAxis(p.x()));
    return pts;
}

void ChartWidget::setScatterPoints(int scatter, const QList<QPointF>& points) {
    if (scatter >= 0 && scatter < static_cast<int>(d_->scatters.size()))
        d_->scatters[static_cast<std::size_t>(scatter)]->replace(d_->toAxis(points));
}

int ChartWidget::lineCount() const { return static_cast<int>(d_->lines.size()); }

void ChartWidget::setTimeRange(double t0, double t1) {
    d_->t0 = t0;
    d_->t1 = t1;
    // Qt Charts re-maps every attached series on each axis change: callers empty the line
    // series first (setLinePoints after), so the change is cheap
    if (d_->logX) {
        if (t0 > 0.0 && t1 > t0) charts::setLogAxis(d_->xLog, t0, t1);  // a log axis has no range <= 0
        d_->placeOverlays();
        return;
    }
    d_->setLinearRange();
    d_->placeOverlays();
}

void ChartWidget::setTimeAxisLabels(bool visible, const QString& title) {
    const bool changed = visible != d_->timeLabels;
    d_->timeLabels = visible;
    for (QAbstractAxis* a : {static_cast<QAbstractAxis*>(d_->x), static_cast<QAbstractAxis*>(d_->xLog)}) {
        a->setLabelsVisible(visible);
        a->setTitleText(title);
        a->setTitleVisible(visible && !title.isEmpty());
    }
    if (changed) d_->relayout();
}

bool ChartWidget::timeAxisLog() const { return d_->logX; }

void ChartWidget::setTimeAxisLog(bool log) {
    if (log == d_->logX) return;
    // the series hold axis values: take them back to t before the switch
    std::vector<QList<QPointF>> linePts, scatterPts;
    auto realPoints = [this](const QXYSeries* series) {
        QList<QPointF> pts = series->points();
        for (QPointF& p : pts) p.setX(d_->fromAxis(p.x()));
        return pts;
    };
    for (const QLineSeries* l : d_->lines) linePts.push_back(realPoints(l));
    for (const QScatterSeries* sc : d_->scatters) scatterPts.push_back(realPoints(sc));
    QAbstractAxis* from = d_->xAxis();
    d_->logX = log;
    QAbstractAxis* to = d_->xAxis();
    QList<QAbstractSeries*> attached = d_->chart->series();
    for (QAbstractSeries* s : attached) s->detachAxis(from);
    d_->chart->removeAxis(from);  // ownership back to us
    from->setParent(this);
    d_->chart->addAxis(to, Qt::AlignBottom);
    for (QAbstractSeries* s : attached) s->attachAxis(to);
    for (std::size_t i = 0; i < d_->lines.size(); ++i) d_->lines[i]->replace(d_->toAxis(linePts[i]));
    for (std::size_t i = 0; i < d_->scatters.size(); ++i) d_->scatters[i]->replace(d_->toAxis(scatterPts[i]));
    d_->lastStep = -1;
    setTimeRange(d_->t0, d_->t1);
    d_->relayout();
}

void ChartWidget::setYAxis(int axis, const NiceRange& range, const QString& title) {
    QCategoryAxis* a = d_->y[axis == 1 ? 1 : 0];
    const bool visible = !title.isEmpty();
    a->setVisible(visible);
    if (a->titleText() != title) a->setTitleText(title);
    a->setTitleVisible(visible);
    NiceRange& cur = d_->yRange[axis == 1 ? 1 : 0];
    if (visible && (cur.lo != range.lo || cur.hi != range.hi || cur.step != range.step ||
                    a->categoriesLabels().isEmpty())) {
        charts::setNiceAxis(a, range);
        cur = range;
    }
    d_->placeOverlays();
}

NiceRange ChartWidget::yRange(int axis) const { return d_->yRange[axis == 1 ? 1 : 0]; }

QString ChartWidget::axisTitle(int axis) const {
    if (axis == 2) return d_->xAxis()->titleText();
    const QCategoryAxis* a = d_->y[axis == 1 ? 1 : 0];
    return a->isVisible() ? a->titleText() : QString();
}

QRectF ChartWidget::plotArea() const {
    return d_->chart->plotArea().translated(d_->view->pos());
}

double ChartWidget::legendBottom() const { return d_->legendContentBottom() + d_->view->pos().y(); }

double ChartWidget::timeAtX(double x) const {
    const QPointF scene = d_->view->mapToScene(QPoint(static_cast<int>(x - d_->view->pos().x()), 0));
    return d_->fromAxis(d_->chart->mapToValue(d_->chart->mapFromScene(scene), d_->anchor).x());
}

double ChartWidget::xOfTime(double t) const {
    return d_->chart->mapToPosition(QPointF(d_->toAxis(t), 0), d_->anchor).x() + d_->view->pos().x();
}

void ChartWidget::setExerciseLines(const std::vector<std::pair<double, QString>>& lines) {
    if (lines == d_->exercise) return;
    d_->exercise = lines;
    d_->placeOverlays();
}

const std::vector<std::pair<double, QString>>& ChartWidget::eventLines() const { return d_->events; }
const std::vector<std::pair<double, QString>>& ChartWidget::exerciseLines() const { return d_->exercise; }

void ChartWidget::setEventLines(const std::vector<std::pair<double, QString>>& lines) {
    d_->events = lines;
    d_->placeOverlays();
}

void ChartWidget::setCursorTime(double t) {
    d_->cursorT = t;
    d_->placeOverlays();
}

void ChartWidget::renderTo(QPainter& painter, const QRectF& target) {
    const bool cursorShown = d_->cursor->isVisible();
    d_->cursor->hide();
    d_->view->scene()->render(&painter, target, d_->view->sceneRect(), Qt::IgnoreAspectRatio);
    d_->cursor->setVisible(cursorShown);
}

void ChartWidget::repaintNow() { d_->view->viewport()->repaint(); }

}  // namespace heavelab::ui
