#include "ui/views/charts/bode_chart.h"
#include "ui/views/charts/chart_overlays.h"

#include <QtCharts/QChart>
#include <QtCharts/QChartView>
#include <QtCharts/QLegend>
#include <QtCharts/QLegendMarker>
#include <QtCharts/QLineSeries>
#include <QtCharts/QLogValueAxis>
#include <QtCharts/QValueAxis>

#include <QGraphicsLayout>
#include <QGraphicsLineItem>
#include <QGraphicsRectItem>
#include <QGraphicsSimpleTextItem>
#include <QPainter>
#include <QResizeEvent>
#include <QTimer>
#include <QVBoxLayout>

#include <array>
#include <cmath>
#include <functional>
#include <memory>

namespace heavelab::ui {
namespace {
constexpr int kLeft = 74, kRight = 74, kTop = 30, kBottom = 8, kBottomLabels = 40;

// relayout once the view (and so the chart) has its new size, as ChartWidget does
class View final : public QChartView {
public:
    using QChartView::QChartView;
    std::function<void()> onResized;

protected:
    void resizeEvent(QResizeEvent* e) override {
        QChartView::resizeEvent(e);
        if (onResized) onResized();
    }
};
}  // namespace

struct BodeChart::Impl {
    QChart* chart = nullptr;
    View* view = nullptr;
    QLogValueAxis* x = nullptr;
    std::array<QValueAxis*, 2> y{};
    QLogValueAxis* yLog = nullptr;  // replaces y[0] once setLogYAxis() is called
    std::vector<int> curveAxis;
    QLineSeries* anchor = nullptr;
    std::vector<QLineSeries*> curves;
    static constexpr int kLanes = 3;
    std::array<std::vector<std::pair<double, QString>>, kLanes> markers;
    std::array<std::unique_ptr<charts::VerticalMarkers>, kLanes> markerLines;
    QGraphicsRectItem* band = nullptr;
    QGraphicsSimpleTextItem* bandLabel = nullptr;
    double band0 = 0, band1 = 0;
    bool labels = true;

    double xOf(double f) const { return chart->mapToPosition(QPointF(f, 0), anchor).x(); }
    void relayout() {
        const QSizeF s = view->size();
        const QRectF want(kLeft, kTop, std::max(10.0, s.width() - kLeft - kRight),
                          std::max(10.0, s.height() - kTop - (labels ? kBottomLabels : kBottom)));
        charts::setFixedPlotArea(chart, s, want);
        chart->legend()->setGeometry(QRectF(4, 0, s.width() - 8, kTop - 10));
        place();
    }
    void place() {
        const QRectF area = chart->plotArea();
        // the lanes' dashes as on the curves; A's natural frequencies dotted as with one lane
        static const Qt::PenStyle kLaneStyle[kLanes] = {Qt::DotLine, Qt::DashLine, Qt::DashDotDotLine};
        int row = 0;  // labels of every lane stacked in one sequence of rows
        for (std::size_t l = 0; l < markerLines.size(); ++l) {
            auto& lines = markerLines[l];
            if (!lines) lines = std::make_unique<charts::VerticalMarkers>(chart, QColor(90, 90, 90), kLaneStyle[l], 50);
            lines->place(markers[l], [this](double f) { return xOf(f); }, area, x->min(), x->max(), labels, 3, row);
            row += static_cast<int>(markers[l].size());
        }
        const bool showBand = band1 > band0;
        band->setVisible(showBand);
        bandLabel->setVisible(showBand && labels);
        if (showBand) {
            const double a = std::clamp(xOf(band0), area.left(), area.right());
            const double b = std::clamp(xOf(band1), area.left(), area.right());
            band->setRect(QRectF(a, area.top(), std::max(1.0, b - a), area.height()));
            bandLabel->setPos(a + 2, area.bottom() - 14);
        }
    }
};

BodeChart::BodeChart(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>()) {
    auto* lay = new QVBoxLayout(this);
    lay->setContentsMargins(0, 0, 0, 0);
    d_->chart = new QChart;
    QChart* c = d_->chart;
    c->setAnimationOptions(QChart::NoAnimation);
    c->setBackgroundRoundness(0);
    c->setBackgroundVisible(false);  // the view paints white (see ChartWidget)
    c->setMargins(QMargins(0, 0, 0, 0));
    c->layout()->setContentsMargins(0, 0, 0, 0);
    QFont lf = c->legend()->font();
    lf.setPointSizeF(7.5);
    c->legend()->setFont(lf);
    c->legend()->detachFromChart();
    c->legend()->setBackgroundVisible(false);
    c->legend()->setMarkerShape(QLegend::MarkerShapeFromSeries);  // a line segment in the curve's dash
    d_->x = new QLogValueAxis;
    d_->x->setBase(10);
    d_->x->setLabelFormat(QStringLiteral("%g"));
    d_->x->setMinorTickCount(8);
    d_->x->setTruncateLabels(false);
    d_->x->setTitleText(QStringLiteral("Frequency f [Hz]"));
    QFont af = d_->x->titleFont();
    af.setPointSizeF(8);
    af.setBold(false);
    d_->x->setTitleFont(af);
    QFont tf = d_->x->labelsFont();
    tf.setPointSizeF(7.5);
    d_->x->setLabelsFont(tf);
    c->addAxis(d_->x, Qt::AlignBottom);
    for (int a = 0; a < 2; ++a) {
        auto* y = new QValueAxis;
        y->setTitleFont(af);
        y->setLabelsFont(tf);
        y->setTickType(QValueAxis::TicksDynamic);
        y->setLabelFormat(QStringLiteral("%g"));
        y->setGridLineVisible(a == 0);
        y->setTruncateLabels(false);
        c->addAxis(y, a == 0 ? Qt::AlignLeft : Qt::AlignRight);
        d_->y[static_cast<std::size_t>(a)] = y;
    }
    d_->anchor = new QLineSeries;
    c->addSeries(d_->anchor);
    d_->anchor->attachAxis(d_->x);
    d_->anchor->attachAxis(d_->y[0]);
    d_->anchor->append(1.0, 0.0);  // a log axis needs a positive point to map
    d_->anchor->setVisible(false);
    d_->band = new QGraphicsRectItem(c);
    d_->band->setBrush(QColor(0, 114, 178, 28));
    d_->band->setPen(Qt::NoPen);
    d_->band->setZValue(-1);
    d_->bandLabel = new QGraphicsSimpleTextItem(c);
    QFont bf = d_->bandLabel->font();
    bf.setPointSizeF(7);
    d_->bandLabel->setFont(bf);
    d_->bandLabel->setBrush(QColor(0, 90, 150));
    d_->view = new View(c, this);
    d_->view->onResized = [this] {
        d_->relayout();
        QTimer::singleShot(0, this, [this] { d_->relayout(); });
    };
    d_->view->setRenderHint(QPainter::Antialiasing, true);
    d_->view->setBackgroundBrush(QBrush(Qt::white));
    d_->view->setFrameShape(QFrame::NoFrame);
    d_->view->setMinimumSize(200, 90);
    lay->addWidget(d_->view);
    setFrequencyRange(0.02, 20.0);
    setYAxis(1, 0, 1, {});
}

BodeChart::~BodeChart() = default;

void BodeChart::resizeEvent(QResizeEvent* e) { QWidget::resizeEvent(e); }



void BodeChart::setFrequencyRange(double f0, double f1) {
    d_->x->setRange(f0, f1);
    d_->place();
}

void BodeChart::setCurves(const std::vector<Curve>& curves) {
    for (QLineSeries* s : d_->curves) {
        d_->chart->removeSeries(s);
        delete s;
    }
    d_->curves.clear();
    d_->curveAxis.clear();
    for (const Curve& c : curves) {
        auto* s = new QLineSeries;
        s->setName(c.name);
        QPen pen(c.color);
        pen.setWidthF(1.4);
        pen.setStyle(c.style);
        s->setPen(pen);
        d_->chart->addSeries(s);
        s->attachAxis(d_->x);
        if (c.axis != 1 && d_->yLog != nullptr)
            s->attachAxis(d_->yLog);
        else
            s->attachAxis(d_->y[c.axis == 1 ? 1 : 0]);
        d_->curves.push_back(s);
        d_->curveAxis.push_back(c.axis == 1 ? 1 : 0);
    }
    d_->chart->legend()->markers(d_->anchor).value(0)->setVisible(false);
}

void BodeChart::setCurvePoints(int curve, const QList<QPointF>& points) {
    if (curve >= 0 && curve < static_cast<int>(d_->curves.size()))
        d_->curves[static_cast<std::size_t>(curve)]->replace(points);
}

QList<QPointF> BodeChart::curvePoints(int curve) const {
    if (curve < 0 || curve >= static_cast<int>(d_->curves.size())) return {};
    return d_->curves[static_cast<std::size_t>(curve)]->points();
}

void BodeChart::setYAxis(int axis, double lo, double hi, const QString& title, double fixedStep) {
    QValueAxis* y = d_->y[axis == 1 ? 1 : 0];
    y->setVisible(!title.isEmpty());
    y->setTitleText(title);
    if (!(hi > lo)) hi = lo + 1;
    const double span = hi - lo;
    const double raw = span / 6;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    double step = 10 * mag;
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (m * mag >= raw) {
            step = m * mag;
            break;
        }
    if (fixedStep > 0) step = fixedStep;
    y->setTickAnchor(0.0);
    y->setTickInterval(step);
    y->setRange(std::floor(lo / step) * step, std::ceil(hi / step) * step);
    d_->place();
}

void BodeChart::setLogYAxis(double lo, double hi, const QString& title) {
    if (d_->yLog == nullptr) {
        auto* y = new QLogValueAxis;
        y->setBase(10);
        y->setLabelFormat(QStringLiteral("%g"));
        y->setMinorTickCount(8);
        y->setTruncateLabels(false);
        y->setTitleFont(d_->y[0]->titleFont());
        y->setLabelsFont(d_->y[0]->labelsFont());
        d_->chart->addAxis(y, Qt::AlignLeft);
        for (std::size_t i = 0; i < d_->curves.size(); ++i)
            if (d_->curveAxis[i] == 0) {
                d_->curves[i]->detachAxis(d_->y[0]);
                d_->curves[i]->attachAxis(y);
            }
        d_->y[0]->setVisible(false);
        d_->yLog = y;
    }
    if (!(lo > 0)) lo = 1e-12;
    if (!(hi > lo)) hi = lo * 10;
    d_->yLog->setTitleText(title);
    d_->yLog->setRange(std::pow(10.0, std::floor(std::log10(lo))), std::pow(10.0, std::ceil(std::log10(hi))));
    d_->place();
}

QString BodeChart::axisTitle(int axis) const {
    if (axis == 2) return d_->x->titleText();
    if (axis == 0 && d_->yLog != nullptr) return d_->yLog->titleText();
    const QValueAxis* y = d_->y[axis == 1 ? 1 : 0];
    return y->isVisible() ? y->titleText() : QString();
}

void BodeChart::setMarkers(const std::vector<std::pair<double, QString>>& markers, int lane) {
    if (lane < 0 || lane >= Impl::kLanes) return;
    d_->markers[static_cast<std::size_t>(lane)] = markers;
    d_->place();
}

std::vector<std::pair<double, QString>> BodeChart::markers(int lane) const {
    if (lane < 0 || lane >= Impl::kLanes) return {};
    return d_->markers[static_cast<std::size_t>(lane)];
}

bool BodeChart::legendDrawsLines() const {
    return d_->chart->legend()->markerShape() == QLegend::MarkerShapeFromSeries;
}

void BodeChart::setBand(double f0, double f1, const QString& label) {
    d_->band0 = f0;
    d_->band1 = f1;
    d_->bandLabel->setText(label);
    d_->place();
}

void BodeChart::setFrequencyLabels(bool visible) {
    d_->labels = visible;
    d_->x->setLabelsVisible(visible);
    d_->x->setTitleVisible(visible);
    d_->relayout();
}

void BodeChart::renderTo(QPainter& painter, const QRectF& target) {
    d_->view->scene()->render(&painter, target, d_->view->sceneRect(), Qt::IgnoreAspectRatio);
}

}  // namespace heavelab::ui
