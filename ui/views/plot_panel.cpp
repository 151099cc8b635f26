#include "ui/views/plot_panel.h"

#include <QActionGroup>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QLabel>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QSettings>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <array>
#include <cmath>

#include "ui/session/run_store.h"
#include "ui/views/axis_scaler.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/decimator.h"

namespace heavelab::ui {
namespace {

// min/max bucket width and simplification tolerance, in pixels: a 2 px column keeps every
// visible extreme, 0.3 px is below what antialiased lines can show
constexpr double kBucketPx = 2.0;
constexpr double kSimplifyTolerancePx = 0.3;
// Adaptive frame rate: a data-only change is drawn once it moves the picture by >= 1.5 px (at 1x
// with a 60 s window that is ~11 Hz, at 10x and faster every tick); view changes, resets and
// the period after a parameter edit are drawn at the next tick.
constexpr double kMinScrollPx = 1.5;
constexpr qint64 kPromptPeriodMs = 150;
constexpr double kFastScrollPx = 60.0;  // per frame: the run scrolls a screen in < 1 s
constexpr qint64 kFastFrameMs = 80;
const char* const kTimeTitle = "Simulated time t [s]";

// The Traces menu stays open while signals are ticked on and off (several in one go); the y-mode
// entries close it as usual.
class TracesMenu final : public QMenu {
public:
    using QMenu::QMenu;

protected:
    void mouseReleaseEvent(QMouseEvent* e) override {
        QAction* a = activeAction();
        if (a != nullptr && a->isEnabled() && a->property("keepOpen").toBool()) {
            a->trigger();
            return;
        }
        QMenu::mouseReleaseEvent(e);
    }
};

struct AxisPlan {
    bool used = false;
    Quantity quantity = Quantity::kLength;
};

}  // namespace

struct PlotPanel::Impl {
    struct Chart {
        ChartWidget* w = nullptr;
        QToolButton* button = nullptr;
        ChartConfig cfg;
        std::array<AxisPlan, 2> axes{};
        std::array<AxisScaler, 2> scaler{AxisScaler(1e-3), AxisScaler(1e-3)};
        std::vector<Sig> shown;      // traces actually on the chart (in cfg order)
        std::vector<int> axisOf;     // per shown trace
        std::vector<int> reversals, liftOffs;  // scatter index per lane (-1: none)
        std::vector<DecimationField> fields;
        std::vector<QList<QPointF>> points;   // [trace * lanes + lane]
        std::vector<FieldRange> ranges;       // idem
        std::vector<QList<QPointF>> lanePoints;
        std::vector<FieldRange> laneRanges;
    };

    explicit Impl(PlotPanel* owner) : q(owner) {}
    void build();
    void buildChart(Chart& c, int index);
    void fillMenu(int index, QMenu* menu);
    void editFixedRange(int index);
    void refresh();
    void markDirty() { dirty = viewDirty = true; }
    void tick();
    void viewRange(double& a, double& b) const;
    double plotWidth() const;
    void updateYAxes(Chart& c, double now);
    void updateMarkers(double a, double b);
    void updateCursor();
    void setView(double a, double b);
    void clampView(double& a, double& b) const;
    bool aboutStatic(const Chart& c) const { return c.cfg.mode == YMode::kAboutStatic; }
    QString axisTitleOf(const Chart& c, int axis) const {
        return (aboutStatic(c) ? QStringLiteral("\u0394 ") : QString()) +
               quantityName(c.axes[static_cast<std::size_t>(axis)].quantity) +
               QStringLiteral(" [%1]").arg(scaleOf(c, axis).unit);
    }
    DisplayScale scaleOf(const Chart& c, int axis) const {
        return displayScale(c.axes[static_cast<std::size_t>(axis)].quantity, aboutStatic(c));
    }

    PlotPanel* q;
    const RunStore* store = nullptr;     // lane A: the time base
    std::vector<const RunStore*> stores;  // every lane
    std::vector<Chart> charts;
    QWidget* chartBox = nullptr;
    QVBoxLayout* chartLayout = nullptr;
    QLabel* readout = nullptr;
    QTimer timer;
    QElapsedTimer wall;

    bool dirty = true;       // something to draw
    bool viewDirty = true;   // more than appended data changed: draw at the next tick
    double drawnLast = 0;    // store lastTime() at the last refresh
    qint64 promptUntil = 0;  // wall ms until which every tick draws (after edits)
    qint64 lastDrawMs = 0;
    bool follow = true;
    double window = 60;
    double t0 = 0, t1 = 60;  // view when not following
    std::uint64_t runId = 0;
    int lastPoints = 0;
    bool profile = qEnvironmentVariableIsSet("HEAVELAB_PROFILE_CHARTS");  // timings on stderr

    bool cursorOn = false;
    double cursorT = 0;
    double dragX = 0, dragT0 = 0, dragT1 = 0;
};

void PlotPanel::Impl::build() {
    auto* outer = new QVBoxLayout(q);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->setSpacing(2);
    chartBox = new QWidget(q);
    chartLayout = new QVBoxLayout(chartBox);
    chartLayout->setContentsMargins(0, 0, 0, 0);
    chartLayout->setSpacing(0);

    const std::vector<ChartConfig> defaults = defaultCharts();
    charts.resize(defaults.size());
    for (std::size_t i = 0; i < charts.size(); ++i) {
        Chart& c = charts[i];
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
        auto* menu = new TracesMenu(c.button);
        c.button->setMenu(menu);
        QObject::connect(menu, &QMenu::aboutToShow, q, [this, index, menu] { fillMenu(index, menu); });
        c.w->setCornerWidget(c.button);

        QObject::connect(c.w, &ChartWidget::hovered, q, [this](double t) {
            cursorOn = true;
            cursorT = t;
            updateCursor();
        });
        QObject::connect(c.w, &ChartWidget::left, q, [this] {
            cursorOn = false;
            updateCursor();
        });
        QObject::connect(c.w, &ChartWidget::pressed, q, [this](double x) {
            dragX = x;
            viewRange(dragT0, dragT1);
        });
        QObject::connect(c.w, &ChartWidget::dragged, q, [this](double x) {
            const double dt = -(x - dragX) / plotWidth() * (dragT1 - dragT0);
            setView(dragT0 + dt, dragT1 + dt);
        });
        QObject::connect(c.w, &ChartWidget::wheeled, q, [this](double t, double steps) {
            if (steps != 0) q->zoom(std::pow(0.8, steps), t);
        });
        QObject::connect(c.w, &ChartWidget::doubleClicked, q, [this] { q->setFollowLive(true); });
        QObject::connect(c.w, &ChartWidget::layoutChanged, q, [this] {
            // a new size: ranges fitted afresh, exactly as a window opened at this size
            for (Chart& ch : charts)
                for (auto& sc : ch.scaler) sc.reset();
            markDirty();
        });
        buildChart(c, index);
    }

    readout = new QLabel(q);
    readout->setObjectName(QStringLiteral("cursorReadout"));
    readout->setTextFormat(Qt::PlainText);
    readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout->setWordWrap(true);  // at 1024 px the values flow onto a second line, never cut
    QFont mono(QStringLiteral("Monospace"));
    mono.setStyleHint(QFont::TypeWriter);
    mono.setPointSizeF(8);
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

void PlotPanel::Impl::buildChart(Chart& c, int index) {
    c.axes = {};
    c.shown.clear();
    c.axisOf.clear();
    for (Sig s : c.cfg.traces) {
        const Quantity qn = traceInfo(s).quantity;
        int axis = -1;
        for (int a = 0; a < 2; ++a) {
            AxisPlan& p = c.axes[static_cast<std::size_t>(a)];
            if (!p.used) {
                p = {true, qn};
                axis = a;
                break;
            }
            if (p.quantity == qn) {
                axis = a;
                break;
            }
        }
        if (axis < 0) continue;  // a third quantity has no axis (the picker prevents it)
        c.shown.push_back(s);
        c.axisOf.push_back(axis);
    }
    const int nl = std::max<int>(1, static_cast<int>(stores.size()));
    static const Qt::PenStyle kLaneStyle[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    std::vector<ChartWidget::Line> lines;
    for (std::size_t i = 0; i < c.shown.size(); ++i) {
        const TraceInfo& t = traceInfo(c.shown[i]);
        for (int l = 0; l < nl; ++l)
            // with lanes the legend uses the short names, or it would not fit one row
            lines.push_back({nl > 1 ? QStringLiteral("%1 \u00b7 %2").arg(t.shortName, laneName(l)) : t.label, t.color,
                             c.axisOf[i], kLaneStyle[l % 3]});
    }
    std::vector<ChartWidget::ScatterStyle> scatters;
    c.reversals.assign(static_cast<std::size_t>(nl), -1);
    c.liftOffs.assign(static_cast<std::size_t>(nl), -1);
    for (std::size_t i = 0; i < c.shown.size(); ++i) {
        for (int l = 0; l < nl; ++l) {
            const QString suffix = nl > 1 ? QStringLiteral(" \u00b7 %1").arg(laneName(l)) : QString();
            if (c.shown[i] == Sig::stroke) {
                c.reversals[static_cast<std::size_t>(l)] = static_cast<int>(scatters.size());
                scatters.push_back({(nl > 1 ? tr("reversal") : tr("stroke reversal")) + suffix, QColor(20, 20, 20), ChartWidget::Shape::kCircle,
                                    l == 0 ? 6.0 : 4.0, c.axisOf[i]});
            }
            if (c.shown[i] == Sig::bit_load) {
                c.liftOffs[static_cast<std::size_t>(l)] = static_cast<int>(scatters.size());
                scatters.push_back({(nl > 1 ? tr("lift-off") : tr("bit lift-off")) + suffix, l == 0 ? QColor(255, 140, 0) : QColor(0, 114, 178),
                                    ChartWidget::Shape::kTriangle, 9, c.axisOf[i]});
            }
        }
    }
    c.w->setSeries(lines, scatters);
    // smallest spans: the chart's (left axis), a readable default per quantity (right axis), so
    // a flat signal never gets an axis at noise scale
    auto defaultSpan = [&](int axis) {
        switch (c.axes[static_cast<std::size_t>(axis)].quantity) {
            case Quantity::kLength: return aboutStatic(c) ? 2.0 : 0.004;  // mm / m
            case Quantity::kVelocity: return 0.01;
            case Quantity::kForce: return 2.0;      // kN
            case Quantity::kPressure: return 0.05;  // MPa
        }
        return 1e-3;
    };
    // the chart's own span is in its default traces' unit: only for that quantity
    const auto defaults = defaultCharts();
    const bool ownSpan = c.cfg.minSpan > 0 && index >= 0 && index < static_cast<int>(defaults.size()) &&
                         !defaults[static_cast<std::size_t>(index)].traces.empty() &&
                         traceInfo(defaults[static_cast<std::size_t>(index)].traces.front()).quantity ==
                             c.axes[0].quantity &&
                         (c.cfg.mode == YMode::kAboutStatic) == (defaults[static_cast<std::size_t>(index)].mode == YMode::kAboutStatic);
    c.scaler[0] = AxisScaler(ownSpan ? c.cfg.minSpan : defaultSpan(0));
    c.scaler[1] = AxisScaler(defaultSpan(1));
    for (int a = 0; a < 2; ++a) {
        // titles with units from the start, before any data
        const AxisPlan& plan = c.axes[static_cast<std::size_t>(a)];
        c.w->setYAxis(a, niceRange(0, 1), plan.used ? axisTitleOf(c, a) : QString());
    }
    for (auto& s : c.scaler) s.reset();
    c.fields.assign(c.shown.size(), {});
    markDirty();
}

void PlotPanel::Impl::fillMenu(int index, QMenu* menu) {
    menu->clear();
    Chart& c = charts[static_cast<std::size_t>(index)];
    menu->addSection(tr("Signals"));
    // quantities already on two axes: a third one cannot be added
    std::vector<Quantity> used;
    for (Sig s : c.shown)
        if (std::find(used.begin(), used.end(), traceInfo(s).quantity) == used.end())
            used.push_back(traceInfo(s).quantity);
    for (const TraceInfo& t : traceCatalog()) {
        const bool on = std::find(c.cfg.traces.begin(), c.cfg.traces.end(), t.sig) != c.cfg.traces.end();
        QAction* a = menu->addAction(QStringLiteral("%1 [%2]").arg(t.label, displayScale(t.quantity, false).unit));
        a->setCheckable(true);
        a->setChecked(on);
        a->setProperty("keepOpen", true);
        a->setEnabled(on || used.size() < 2 ||
                      std::find(used.begin(), used.end(), t.quantity) != used.end());
        const Sig sig = t.sig;
        QObject::connect(a, &QAction::toggled, q, [this, index, sig](bool checked) {
            ChartConfig cfg = charts[static_cast<std::size_t>(index)].cfg;
            auto it = std::find(cfg.traces.begin(), cfg.traces.end(), sig);
            if (checked && it == cfg.traces.end()) cfg.traces.push_back(sig);
            if (!checked && it != cfg.traces.end()) cfg.traces.erase(it);
            q->setChartConfig(index, cfg);
            emit q->layoutEdited();
        });
    }
    menu->addSection(tr("Y axis"));
    auto* group = new QActionGroup(menu);
    const std::pair<YMode, QString> modes[] = {
        {YMode::kAuto, tr("Auto range")},
        {YMode::kAboutStatic, tr("About the static position (offset removed)")},
        {YMode::kFixed, tr("Fixed range\u2026")}};
    for (const auto& [mode, text] : modes) {
        QAction* a = menu->addAction(text);
        a->setCheckable(true);
        a->setChecked(c.cfg.mode == mode);
        group->addAction(a);
        const YMode m = mode;
        QObject::connect(a, &QAction::triggered, q, [this, index, m] {
            if (m == YMode::kFixed) {
                editFixedRange(index);
                return;
            }
            ChartConfig cfg = charts[static_cast<std::size_t>(index)].cfg;
            cfg.mode = m;
            q->setChartConfig(index, cfg);
            emit q->layoutEdited();
        });
    }
    menu->addSeparator();
    QAction* reset = menu->addAction(tr("Reset this chart"));
    QObject::connect(reset, &QAction::triggered, q, [this, index] {
        q->setChartConfig(index, defaultCharts()[static_cast<std::size_t>(index)]);
        emit q->layoutEdited();
    });
}

void PlotPanel::Impl::editFixedRange(int index) {
    Chart& c = charts[static_cast<std::size_t>(index)];
    QDialog dlg(q);
    dlg.setWindowTitle(tr("Fixed y range"));
    auto* form = new QFormLayout(&dlg);
    const QString unit = scaleOf(c, 0).unit;
    auto* lo = new QDoubleSpinBox(&dlg);
    auto* hi = new QDoubleSpinBox(&dlg);
    const NiceRange cur = c.w->yRange(0);
    for (QDoubleSpinBox* b : {lo, hi}) {
        b->setRange(-1e9, 1e9);
        b->setDecimals(4);
        b->setSuffix(QLatin1Char(' ') + unit);
    }
    lo->setValue(c.cfg.mode == YMode::kFixed ? c.cfg.fixedLo : cur.lo);
    hi->setValue(c.cfg.mode == YMode::kFixed ? c.cfg.fixedHi : cur.hi);
    form->addRow(tr("From"), lo);
    form->addRow(tr("To"), hi);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dlg);
    form->addRow(buttons);
    QObject::connect(buttons, &QDialogButtonBox::accepted, &dlg, &QDialog::accept);
    QObject::connect(buttons, &QDialogButtonBox::rejected, &dlg, &QDialog::reject);
    if (dlg.exec() != QDialog::Accepted || !(hi->value() > lo->value())) return;
    ChartConfig cfg = c.cfg;
    cfg.mode = YMode::kFixed;
    cfg.fixedLo = lo->value();
    cfg.fixedHi = hi->value();
    q->setChartConfig(index, cfg);
    emit q->layoutEdited();
}

double PlotPanel::Impl::plotWidth() const {
    const double w = charts.empty() ? 0 : charts[0].w->plotArea().width();
    return w > 20 ? w : 800.0;
}

void PlotPanel::Impl::viewRange(double& a, double& b) const {
    if (follow) {
        b = std::max(store != nullptr ? store->lastTime() : 0.0, window);
        a = b - window;
    } else {
        a = t0;
        b = t1;
    }
}

void PlotPanel::Impl::tick() {
    if (!dirty || !q->isVisible()) return;
    if (!viewDirty && follow && wall.elapsed() >= promptUntil && store != nullptr) {
        double a = 0, b = 0;
        viewRange(a, b);
        const double px = (store->lastTime() - drawnLast) * plotWidth() / (b - a);
        if (px < kMinScrollPx) return;
        // far faster than real time, nobody reads single frames: 12 Hz leaves the CPU to the
        // model (on a 2-core machine the UI thread and the worker share the cores)
        if (px > kFastScrollPx && wall.elapsed() - lastDrawMs < kFastFrameMs) return;
    }
    refresh();
}

void PlotPanel::Impl::refresh() {
    dirty = viewDirty = false;
    lastDrawMs = wall.elapsed();
    if (store == nullptr) return;
    // hysteresis is for live scrolling only: a still picture (paused, or a view into the past)
    // fits its data exactly, so the same run and view always look the same
    const bool live = follow && store->lastTime() != drawnLast;
    drawnLast = store->lastTime();
    double a = 0, b = 0;
    viewRange(a, b);
    const double bucket = kBucketPx * (b - a) / plotWidth();
    long k0 = store->lowerBound(a);
    long k1 = store->lowerBound(b);
    if (k0 > store->firstRow()) --k0;  // one sample either side: lines reach the edges
    if (k1 < store->rows()) ++k1;
    QElapsedTimer prof;
    prof.start();
    const double now = static_cast<double>(wall.elapsed()) * 1e-3;
    lastPoints = 0;
    const SignalRow& st = store->staticRow();
    for (Chart& c : charts) {
        for (std::size_t i = 0; i < c.shown.size(); ++i) {
            const DisplayScale ds = scaleOf(c, c.axisOf[i]);
            const auto s = static_cast<std::size_t>(c.shown[i]);
            c.fields[i] = {c.shown[i], ds.factor, aboutStatic(c) ? static_cast<double>(st[s]) : 0.0};
        }
        const std::size_t nl = stores.size(), nt = c.shown.size();
        c.points.assign(nt * nl, {});
        c.ranges.assign(nt * nl, {});
        for (std::size_t l = 0; l < nl; ++l) {
            if (l > 0 && aboutStatic(c)) {
                const SignalRow& sl = stores[l]->staticRow();
                for (std::size_t i = 0; i < nt; ++i) c.fields[i].offset = sl[static_cast<std::size_t>(c.shown[i])];
            }
            decimateMinMax(*stores[l], k0, k1, bucket, a, b, c.fields, c.lanePoints, c.laneRanges);
            for (std::size_t i = 0; i < nt; ++i) {
                c.points[i * nl + l] = std::move(c.lanePoints[i]);
                c.ranges[i * nl + l] = c.laneRanges[i];
            }
        }
        // axes before data: the simplification needs the final pixel scale; emptying the
        // series first makes the axis changes free (Qt Charts re-maps attached series)
        for (int i = 0; i < c.w->lineCount(); ++i) c.w->setLinePoints(i, {});
        c.w->setTimeRange(a, b);
        if (!live)
            for (auto& sc : c.scaler) sc.reset();
        updateYAxes(c, now);
        const double sx = plotWidth() / (b - a);
        for (std::size_t j = 0; j < c.points.size(); ++j) {
            const NiceRange yr = c.w->yRange(c.axisOf[j / stores.size()]);
            const double sy = c.w->plotArea().height() / std::max(1e-12, yr.hi - yr.lo);
            simplifyPolyline(c.points[j], sx, sy, kSimplifyTolerancePx);
            c.w->setLinePoints(static_cast<int>(j), c.points[j]);
            lastPoints += static_cast<int>(c.points[j].size());
        }
    }
    updateMarkers(a, b);
    updateCursor();
    if (profile) qInfo("refresh: %.2f ms, %d points", static_cast<double>(prof.nsecsElapsed()) * 1e-6, lastPoints);
}

void PlotPanel::Impl::updateYAxes(Chart& c, double now) {
    for (int a = 0; a < 2; ++a) {
        const AxisPlan& plan = c.axes[static_cast<std::size_t>(a)];
        if (!plan.used) {
            c.w->setYAxis(a, NiceRange{}, QString());
            continue;
        }
        const QString title = axisTitleOf(c, a);
        if (c.cfg.mode == YMode::kFixed && a == 0) {
            c.w->setYAxis(a, NiceRange{c.cfg.fixedLo, c.cfg.fixedHi, niceRange(c.cfg.fixedLo, c.cfg.fixedHi, kAxisTicks, 0).step}, title);
            continue;
        }
        FieldRange r;
        for (std::size_t j = 0; j < c.ranges.size(); ++j) {
            if (c.axisOf[j / std::max<std::size_t>(1, stores.size())] != a || !c.ranges[j].valid) continue;
            if (!r.valid) r = c.ranges[j];
            else { r.min = std::min(r.min, c.ranges[j].min); r.max = std::max(r.max, c.ranges[j].max); }
        }
        if (!r.valid) {
            if (c.w->axisTitle(a) != title) c.w->setYAxis(a, niceRange(0, 1), title);
            continue;
        }
        AxisScaler& s = c.scaler[static_cast<std::size_t>(a)];
        if (s.update(r.min, r.max, now) || c.w->axisTitle(a) != title) c.w->setYAxis(a, s.range(), title);
    }
}

void PlotPanel::Impl::updateMarkers(double a, double b) {
    std::vector<std::pair<double, QString>> events, exercise;
    for (Chart& c : charts) {
        for (std::size_t l = 0; l < stores.size(); ++l) {
            const auto& ms = stores[l]->markers();
            auto it = std::lower_bound(ms.begin(), ms.end(), a, [](const Marker& m, double t) { return m.t < t; });
            QList<QPointF> rev, lift;
            for (; it != ms.end() && it->t <= b; ++it) {
                if (it->kind == MarkerKind::kStrokeReversal) rev.append(QPointF(it->t, it->value));
                else if (it->kind == MarkerKind::kLiftOff) lift.append(QPointF(it->t, it->value));
                else if (&c != &charts.front()) continue;
                else if (it->kind == MarkerKind::kEvent) {
                    // the same event in every lane: one line
                    if (exercise.empty() || exercise.back().first != it->t || exercise.back().second != it->label)
                        exercise.emplace_back(it->t, it->label);
                } else {
                    events.emplace_back(it->t, it->label);
                }
            }
            const SignalRow& st = stores[l]->staticRow();
            auto place = [&](int scatter, const QList<QPointF>& pts, Sig sig) {
                if (scatter < 0) return;
                const auto i = std::find(c.shown.begin(), c.shown.end(), sig) - c.shown.begin();
                const DisplayScale ds = scaleOf(c, c.axisOf[static_cast<std::size_t>(i)]);
                const double off = aboutStatic(c) ? st[static_cast<std::size_t>(sig)] : 0.0;
                QList<QPointF> out;
                out.reserve(pts.size());
                for (const QPointF& p : pts) out.append(QPointF(p.x(), (p.y() - off) * ds.factor));
                c.w->setScatterPoints(scatter, out);
            };
            place(c.reversals[l], rev, Sig::stroke);
            place(c.liftOffs[l], lift, Sig::bit_load);
        }
    }
    std::sort(events.begin(), events.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::sort(exercise.begin(), exercise.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    exercise.erase(std::unique(exercise.begin(), exercise.end()), exercise.end());
    for (Chart& c : charts) {
        c.w->setEventLines(events);
        c.w->setExerciseLines(exercise);
    }
}

void PlotPanel::Impl::updateCursor() {
    const bool show = cursorOn && store != nullptr && !store->empty();
    double a = 0, b = 0;
    viewRange(a, b);
    for (Chart& c : charts) c.w->setCursorTime(show && cursorT >= a && cursorT <= b ? cursorT : std::nan(""));
    if (!show) {
        readout->setText(tr("Hover a chart to read the values \u00b7 wheel: zoom time \u00b7 drag: pan "
                            "through the run \u00b7 double-click: follow live \u00b7 Traces: choose signals "
                            "and y axis"));
        return;
    }
    const long k = store->nearest(cursorT);
    if (store->row(k) == nullptr) return;
    QStringList groups;
    groups << tr("t = %1 s").arg(store->time(k), 0, 'f', 3);
    const bool lanes = stores.size() > 1;
    for (const Chart& c : charts) {
        QStringList parts;
        for (std::size_t i = 0; i < c.shown.size(); ++i) {
            const auto s = static_cast<std::size_t>(c.shown[i]);
            const DisplayScale ds = scaleOf(c, c.axisOf[i]);
            QStringList values;
            for (std::size_t l = 0; l < stores.size(); ++l) {
                const float* row = stores[l]->row(k);
                if (row == nullptr) continue;
                const double off = aboutStatic(c) ? stores[l]->staticRow()[s] : 0.0;
                const double v = (static_cast<double>(row[s]) - off) * ds.factor;
                values << (lanes ? laneName(static_cast<int>(l)) + QLatin1Char(' ') : QString()) +
                              QString::number(v, 'f', ds.decimals);
            }
            parts << QStringLiteral("%1 %2 %3").arg(traceInfo(c.shown[i]).shortName, values.join(QLatin1Char(' ')), ds.unit);
        }
        if (!parts.isEmpty()) groups << parts.join(QStringLiteral("  "));
    }
    readout->setText(groups.join(QStringLiteral(" | ")));
}

void PlotPanel::Impl::clampView(double& a, double& b) const {
    const double span = std::clamp(b - a, kMinViewSpan, kMaxViewSpan);
    b = a + span;
    if (store == nullptr || store->empty()) return;
    // the whole run can be reached, and nothing before its first sample or after its last
    const double lo = store->firstTime(), hi = std::max(store->lastTime(), lo + span);
    if (a < lo) { a = lo; b = lo + span; }
    if (b > hi) { b = hi; a = std::max(lo, hi - span); }
}

void PlotPanel::Impl::setView(double a, double b) {
    clampView(a, b);
    cursorOn = false;  // the read-out belonged to the old view; the next mouse move brings it back
    const bool wasFollowing = follow;
    follow = false;
    t0 = a;
    t1 = b;
    markDirty();
    if (wasFollowing) emit q->followLiveChanged(false);
}

// ---- PlotPanel

PlotPanel::PlotPanel(QWidget* parent) : QWidget(parent), d_(std::make_unique<Impl>(this)) { d_->build(); }

PlotPanel::~PlotPanel() = default;

void PlotPanel::setStores(const std::vector<const RunStore*>& stores) {
    const bool rebuild = stores.size() != d_->stores.size();
    d_->stores = stores;
    d_->store = stores.empty() ? nullptr : stores.front();
    if (rebuild)
        for (int i = 0; i < chartCount(); ++i) d_->buildChart(d_->charts[static_cast<std::size_t>(i)], i);
    d_->markDirty();
}

int PlotPanel::laneCount() const { return static_cast<int>(d_->stores.size()); }

void PlotPanel::onBatch(const SimBatch& batch) {
    if (batch.runId != d_->runId) {
        // a new run (reset, scenario, re-balancing edit): its history starts at t = 0
        d_->runId = batch.runId;
        for (auto& c : d_->charts)
            for (auto& s : c.scaler) s.reset();
        setFollowLive(true);
        d_->markDirty();
    }
    d_->dirty = true;
    // right after an edit: draw its first samples now instead of at the next tick
    if (d_->wall.elapsed() < d_->promptUntil && isVisible()) d_->refresh();
}

int PlotPanel::chartCount() const { return static_cast<int>(d_->charts.size()); }
const ChartConfig& PlotPanel::chartConfig(int chart) const { return d_->charts[static_cast<std::size_t>(chart)].cfg; }
ChartWidget* PlotPanel::chart(int i) const { return d_->charts[static_cast<std::size_t>(i)].w; }
QToolButton* PlotPanel::optionsButton(int i) const { return d_->charts[static_cast<std::size_t>(i)].button; }

void PlotPanel::setChartConfig(int chart, const ChartConfig& config) {
    if (chart < 0 || chart >= chartCount()) return;
    Impl::Chart& c = d_->charts[static_cast<std::size_t>(chart)];
    c.cfg = config;
    d_->buildChart(c, chart);
    d_->refresh();
}

void PlotPanel::resetLayout() {
    const auto defaults = defaultCharts();
    for (int i = 0; i < chartCount(); ++i) setChartConfig(i, defaults[static_cast<std::size_t>(i)]);
}

void PlotPanel::saveLayout(QSettings& s) const {
    s.beginWriteArray(QStringLiteral("charts"), chartCount());
    for (int i = 0; i < chartCount(); ++i) {
        s.setArrayIndex(i);
        const ChartConfig& c = chartConfig(i);
        QStringList keys;
        for (Sig sig : c.traces) keys << QString::fromUtf8(signalSpec(sig).key.data(), static_cast<qsizetype>(signalSpec(sig).key.size()));
        s.setValue(QStringLiteral("traces"), keys);
        s.setValue(QStringLiteral("yMode"), yModeName(c.mode));
        s.setValue(QStringLiteral("fixedLo"), c.fixedLo);
        s.setValue(QStringLiteral("fixedHi"), c.fixedHi);
    }
    s.endArray();
}

void PlotPanel::restoreLayout(QSettings& s) {
    const int n = s.beginReadArray(QStringLiteral("charts"));
    const auto defaults = defaultCharts();
    for (int i = 0; i < std::min(n, chartCount()); ++i) {
        s.setArrayIndex(i);
        ChartConfig c = defaults[static_cast<std::size_t>(i)];
        if (s.contains(QStringLiteral("traces"))) {
            c.traces.clear();
            for (const QString& k : s.value(QStringLiteral("traces")).toStringList())
                if (const SignalSpec* spec = findSignal(k.toStdString())) c.traces.push_back(spec->id);
        }
        const QString mode = s.value(QStringLiteral("yMode")).toString();
        for (YMode m : {YMode::kAuto, YMode::kFixed, YMode::kAboutStatic})
            if (mode == yModeName(m)) c.mode = m;
        c.fixedLo = s.value(QStringLiteral("fixedLo"), c.fixedLo).toDouble();
        c.fixedHi = s.value(QStringLiteral("fixedHi"), c.fixedHi).toDouble();
        if (!(c.fixedHi > c.fixedLo)) c.mode = c.mode == YMode::kFixed ? YMode::kAuto : c.mode;
        setChartConfig(i, c);
    }
    s.endArray();
}

void PlotPanel::setWindowSeconds(double seconds) {
    d_->window = std::clamp(seconds, 10.0, 600.0);
    d_->markDirty();
}

double PlotPanel::windowSeconds() const { return d_->window; }
bool PlotPanel::followLive() const { return d_->follow; }

void PlotPanel::setFollowLive(bool follow) {
    if (follow == d_->follow) return;
    d_->cursorOn = false;
    if (!follow) d_->viewRange(d_->t0, d_->t1);
    d_->follow = follow;
    d_->markDirty();
    emit followLiveChanged(follow);
}

void PlotPanel::setView(double t0, double t1) {
    if (t1 < t0) std::swap(t0, t1);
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
    const double span = std::clamp((b - a) * factor, kMinViewSpan, kMaxViewSpan);
    const double f = span / (b - a);
    const double anchor = std::clamp(anchorTime, a, b);
    setView(anchor - (anchor - a) * f, anchor + (b - anchor) * f);
}

void PlotPanel::pan(double seconds) { setView(viewStart() + seconds, viewEnd() + seconds); }

void PlotPanel::showRunStart() {
    const double span = viewEnd() - viewStart();
    const double t0 = d_->store != nullptr ? d_->store->firstTime() : 0.0;
    setView(t0, t0 + span);
}

void PlotPanel::refreshNow() { d_->refresh(); }

void PlotPanel::drawPromptly() {
    d_->promptUntil = d_->wall.elapsed() + kPromptPeriodMs;
    d_->viewDirty = true;
    d_->dirty = true;
}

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
    d_->markDirty();
}

}  // namespace heavelab::ui
