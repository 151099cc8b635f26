#include "ui/views/plot_panel.h"

#include <QElapsedTimer>
#include <QLabel>
#include <QPainter>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <utility>

#include "ui/session/run_store.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/plot/chart_refresh.h"
#include "ui/views/plot/cursor_readout.h"
#include "ui/views/plot/layout_settings.h"
#include "ui/views/plot/plot_chart.h"
#include "ui/views/plot/plot_markers.h"
#include "ui/views/plot/refresh_pacer.h"
#include "ui/views/plot/time_view.h"
#include "ui/views/plot/traces_menu.h"
#include "ui/views/unit_choice.h"

namespace heavelab::ui {
namespace {

const char* const kTimeTitle = "Simulated time t [s]";

}  // namespace

struct PlotPanel::Impl {
    explicit Impl(PlotPanel* owner) : q(owner) {}
    void build();
    void connectChart(ChartWidget* w);
    void rebuild(int index) {
        buildPlotChart(charts[static_cast<std::size_t>(index)], index, static_cast<int>(stores.size()));
        pacer.markDirty();
    }
    void resetScalers() {
        for (PlotChart& c : charts)
            for (auto& s : c.scaler) s.reset();
    }
    RunExtent extent() const {
        if (store == nullptr) return {};
        return {store->empty(), store->firstTime(), store->lastTime()};
    }
    TimeRange range() const { return view.range(extent()); }
    // After a move of the time view: redraw, and tell when it left follow mode.
    void moved(bool followChanged) {
        cursorOn = false;  // the read-out belonged to the old view; the next mouse move brings it back
        pacer.markDirty();
        if (followChanged) emit q->followLiveChanged(view.following());
    }
    double plotWidth() const;
    void tick();
    void refresh();
    void updateCursor();

    PlotPanel* q;
    const RunStore* store = nullptr;      // lane A: the time base
    std::vector<const RunStore*> stores;  // every lane
    std::vector<PlotChart> charts;
    QWidget* chartBox = nullptr;
    QLabel* readout = nullptr;
    QTimer timer;
    QElapsedTimer wall;
    RefreshPacer pacer;
    TimeView view;
    std::uint64_t runId = 0;
    int lastPoints = 0;
    bool profile = qEnvironmentVariableIsSet("HEAVELAB_PROFILE_CHARTS");  // timings on stderr
    bool cursorOn = false;
    double cursorT = 0;
};

void PlotPanel::Impl::build() {
    auto* outer = new QVBoxLayout(q);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->setSpacing(2);
    chartBox = new QWidget(q);
    auto* chartLayout = new QVBoxLayout(chartBox);
    chartLayout->setContentsMargins(0, 0, 0, 0);
    chartLayout->setSpacing(0);

    const std::vector<ChartConfig> defaults = defaultCharts();
    charts.resize(defaults.size());
    for (std::size_t i = 0; i < charts.size(); ++i) {
        PlotChart& c = charts[i];
        c.cfg = defaults[i];
        const int index = static_cast<int>(i);
        c.w = new ChartWidget(chartBox);
        c.w->setObjectName(QStringLiteral("chart%1").arg(i));
        const bool bottom = i + 1 == charts.size();
        c.w->setTimeAxisLabels(bottom, bottom ? QString::fromUtf8(kTimeTitle) : QString());
        chartLayout->addWidget(c.w, bottom ? 6 : 5);  // the bottom chart also carries the time axis

        c.button = new QToolButton(c.w);
        c.button->setObjectName(QStringLiteral("chartOptions%1").arg(i));
        c.button->setText(tr("Traces"));
        c.button->setStyleSheet(QStringLiteral("QToolButton { font-size: 8pt; padding: 0px 2px; }"));
        c.button->setToolTip(tr("Choose the signals of this chart and how its y axis scales"));
        c.button->setPopupMode(QToolButton::InstantPopup);
        c.button->setAutoRaise(true);
        TracesMenu::Hooks hooks{[this, i]() -> const PlotChart& { return charts[i]; },
                                [this, index](const ChartConfig& cfg) {
                                    q->setChartConfig(index, cfg);
                                    emit q->layoutEdited();
                                }};
        c.button->setMenu(new TracesMenu(defaults[i], std::move(hooks), q, c.button));
        c.w->setCornerWidget(c.button);
        connectChart(c.w);
        rebuild(index);
    }

    readout = makeReadoutLabel(q);
    outer->addWidget(chartBox, 1);
    outer->addWidget(readout, 0);

    wall.start();
    timer.setInterval(kRefreshIntervalMs);
    QObject::connect(&timer, &QTimer::timeout, q, [this] { tick(); });
    timer.start();
    updateCursor();
}

// Mouse input of one chart: hover = cursor, drag = pan, wheel = zoom time, double-click = follow.
void PlotPanel::Impl::connectChart(ChartWidget* w) {
    QObject::connect(w, &ChartWidget::hovered, q, [this](double t) {
        cursorOn = true;
        cursorT = t;
        updateCursor();
    });
    QObject::connect(w, &ChartWidget::left, q, [this] {
        cursorOn = false;
        updateCursor();
    });
    QObject::connect(w, &ChartWidget::pressed, q, [this](double x) { view.beginDrag(x, extent()); });
    QObject::connect(w, &ChartWidget::dragged, q, [this](double x) { moved(view.dragTo(x, plotWidth(), extent())); });
    QObject::connect(w, &ChartWidget::wheeled, q, [this](double t, double steps) {
        if (steps != 0) q->zoom(std::pow(0.8, steps), t);
    });
    QObject::connect(w, &ChartWidget::doubleClicked, q, [this] { q->setFollowLive(true); });
    QObject::connect(w, &ChartWidget::layoutChanged, q, [this] {
        // a new size: ranges fitted afresh, exactly as a window opened at this size
        resetScalers();
        pacer.markDirty();
    });
}

double PlotPanel::Impl::plotWidth() const {
    const double w = charts.empty() ? 0 : charts[0].w->plotArea().width();
    return w > 20 ? w : 800.0;
}

void PlotPanel::Impl::tick() {
    if (!pacer.dirty() || !q->isVisible()) return;
    if (pacer.onlyScrolling(wall.elapsed()) && view.following() && store != nullptr) {
        const double px = (store->lastTime() - pacer.drawnUpTo()) * plotWidth() / range().span();
        if (!pacer.scrollDue(wall.elapsed(), px)) return;
    }
    refresh();
}

void PlotPanel::Impl::refresh() {
    pacer.drawing(wall.elapsed());
    if (store == nullptr) return;
    // hysteresis is for live scrolling only: a still picture (paused, or a view into the past)
    // fits its data exactly, so the same run and view always look the same
    const bool fresh = pacer.takeData(store->lastTime());
    const bool live = view.following() && fresh;
    const TimeRange r = range();
    const RefreshWindow win = refreshWindow(*store, r, plotWidth());
    QElapsedTimer prof;
    prof.start();
    const double now = static_cast<double>(wall.elapsed()) * 1e-3;
    lastPoints = 0;
    for (PlotChart& c : charts) lastPoints += drawPlotChart(c, stores, win, live, now);
    placeMarkers(charts, stores, r);
    updateCursor();
    if (profile) qInfo("refresh: %.2f ms, %d points", static_cast<double>(prof.nsecsElapsed()) * 1e-6, lastPoints);
}

void PlotPanel::Impl::updateCursor() {
    const bool show = cursorOn && store != nullptr && !store->empty();
    const TimeRange r = range();
    const double at = show && cursorT >= r.start && cursorT <= r.end ? cursorT : std::nan("");
    for (PlotChart& c : charts) c.w->setCursorTime(at);
    if (!show) {
        readout->setText(readoutHint());
        return;
    }
    if (const auto text = readoutText(charts, stores, cursorT)) readout->setText(*text);
}

// ---- PlotPanel

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>(this)) {
    d_->build();
    // axis titles, scales and the smallest spans follow the unit system
    connect(&UnitChoice::instance(), &UnitChoice::changed, this, [this] {
        for (int i = 0; i < chartCount(); ++i) d_->rebuild(i);
        d_->refresh();
    });
}

PlotPanel::~PlotPanel() = default;

void PlotPanel::setStores(const std::vector<const RunStore*>& stores) {
    const bool rebuild = stores.size() != d_->stores.size();
    d_->stores = stores;
    d_->store = stores.empty() ? nullptr : stores.front();
    if (rebuild)
        for (int i = 0; i < chartCount(); ++i) d_->rebuild(i);
    d_->pacer.markDirty();
}

int PlotPanel::laneCount() const { return static_cast<int>(d_->stores.size()); }

void PlotPanel::onBatch(const SimBatch& batch) {
    if (batch.runId != d_->runId) {
        // a new run (reset, scenario, re-balancing edit): its history starts at t = 0
        d_->runId = batch.runId;
        d_->resetScalers();
        setFollowLive(true);
        d_->pacer.markDirty();
    }
    d_->pacer.markData();
    // the run's end moved back (a replay scrubbed or played again from the start): a new
    // picture, not a scroll
    if (d_->store != nullptr && d_->store->lastTime() < d_->pacer.drawnUpTo()) d_->pacer.markDirty();
    // right after an edit: draw its first samples now instead of at the next tick
    if (d_->pacer.prompt(d_->wall.elapsed()) && isVisible()) d_->refresh();
}

int PlotPanel::chartCount() const { return static_cast<int>(d_->charts.size()); }
const ChartConfig& PlotPanel::chartConfig(int chart) const { return d_->charts[static_cast<std::size_t>(chart)].cfg; }
ChartWidget* PlotPanel::chart(int i) const { return d_->charts[static_cast<std::size_t>(i)].w; }
QToolButton* PlotPanel::optionsButton(int i) const { return d_->charts[static_cast<std::size_t>(i)].button; }

void PlotPanel::setChartConfig(int chart, const ChartConfig& config) {
    if (chart < 0 || chart >= chartCount()) return;
    d_->charts[static_cast<std::size_t>(chart)].cfg = config;
    d_->rebuild(chart);
    d_->refresh();
}

void PlotPanel::resetLayout() {
    const auto defaults = defaultCharts();
    for (int i = 0; i < chartCount(); ++i) setChartConfig(i, defaults[static_cast<std::size_t>(i)]);
}

void PlotPanel::saveLayout(QSettings& s) const {
    std::vector<ChartConfig> configs;
    for (const PlotChart& c : d_->charts) configs.push_back(c.cfg);
    writeChartLayout(s, configs);
}

void PlotPanel::restoreLayout(QSettings& s) {
    const std::vector<ChartConfig> configs = readChartLayout(s, chartCount());
    for (std::size_t i = 0; i < configs.size(); ++i) setChartConfig(static_cast<int>(i), configs[i]);
}

void PlotPanel::setWindowSeconds(double seconds) {
    d_->view.setWindow(seconds);
    d_->pacer.markDirty();
}

double PlotPanel::windowSeconds() const { return d_->view.window(); }
bool PlotPanel::followLive() const { return d_->view.following(); }

void PlotPanel::setFollowLive(bool follow) {
    if (d_->view.setFollow(follow, d_->extent())) d_->moved(true);
}

void PlotPanel::setView(double t0, double t1) { d_->moved(d_->view.setView(t0, t1, d_->extent())); }
double PlotPanel::viewStart() const { return d_->range().start; }
double PlotPanel::viewEnd() const { return d_->range().end; }
void PlotPanel::zoom(double factor, double anchorTime) { d_->moved(d_->view.zoom(factor, anchorTime, d_->extent())); }
void PlotPanel::pan(double seconds) { d_->moved(d_->view.pan(seconds, d_->extent())); }
void PlotPanel::showRunStart() { d_->moved(d_->view.showStart(d_->extent())); }

void PlotPanel::refreshNow() { d_->refresh(); }
void PlotPanel::drawPromptly() { d_->pacer.drawPromptly(d_->wall.elapsed()); }

void PlotPanel::repaintNow() {
    for (auto& c : d_->charts) c.w->repaintNow();
}

int PlotPanel::pointCount() const { return d_->lastPoints; }

QList<QPointF> PlotPanel::seriesPoints(int chart, int line) const {
    if (chart < 0 || chart >= chartCount()) return {};
    return d_->charts[static_cast<std::size_t>(chart)].w->linePoints(line);
}

QString PlotPanel::cursorText() const { return d_->readout->text(); }

void PlotPanel::setCursorTime(double t) {
    d_->cursorOn = true;
    d_->cursorT = t;
    d_->updateCursor();
}

void PlotPanel::clearCursor() {
    d_->cursorOn = false;
    d_->updateCursor();
}

QString PlotPanel::axisTitle(int chart, int axis) const {
    if (chart < 0 || chart >= chartCount()) return {};
    return d_->charts[static_cast<std::size_t>(chart)].w->axisTitle(axis);
}

QSize PlotPanel::chartsSize() const { return d_->chartBox->size(); }

void PlotPanel::renderCharts(QPainter& painter, const QRectF& target) {
    const QSizeF total = d_->chartBox->size();
    const double sx = target.width() / std::max(1.0, total.width());
    const double sy = target.height() / std::max(1.0, total.height());
    for (auto& c : d_->charts) {
        c.button->hide();  // the options button is not part of a picture
        const QRect g = c.w->geometry();  // within chartBox
        c.w->renderTo(painter, QRectF(target.left() + g.left() * sx, target.top() + g.top() * sy,
                                      g.width() * sx, g.height() * sy));
        c.button->show();
    }
}

void PlotPanel::showEvent(QShowEvent* e) {
    QWidget::showEvent(e);
    d_->pacer.markDirty();
}

}  // namespace heavelab::ui
