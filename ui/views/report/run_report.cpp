#include "ui/views/report/run_report.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEvent>
#include <QEventLoop>
#include <QFileInfo>
#include <QPainter>
#include <QSysInfo>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include "model/analysis/modal.h"
#include "model/run/lanes.h"
#include "ui/session/messages.h"
#include "ui/session/run_store.h"
#include "ui/session/scenario_session.h"
#include "ui/session/sim_controller.h"
#include "ui/views/bode_panel.h"
#include "ui/views/charts/bode_chart.h"
#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "ui/views/unit_system.h"
#include "ui/views/report/report_sections.h"
#include "ui/views/study/operability_view.h"
#include "ui/views/study/sweep_view.h"
#include "ui/views/window/build_version.h"

namespace heavelab::ui {
namespace {

QString fixed(double v, const char* fmt) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return QString::fromLatin1(buf);
}

double msSince(const QElapsedTimer& t) { return static_cast<double>(t.nsecsElapsed()) * 1e-6; }

// Fits a w x h picture into target, keeping its aspect ratio, top-left aligned.
QRectF fitted(const QRectF& target, QSizeF size) {
    if (size.isEmpty()) return target;
    const double s = std::min(target.width() / size.width(), target.height() / size.height());
    return {target.topLeft(), QSizeF(size.width() * s, size.height() * s)};
}

void settle() {
    for (int i = 0; i < 3; ++i) {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
        QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
    }
}

}  // namespace

QString paramDefaultText(const ParamSpec& spec) {
    if (spec.derivable) return QStringLiteral("derived");
    return reportParamText(Params(), spec);
}

std::vector<const ParamSpec*> changedFromDefaults(const Params& p) {
    const Params defaults;
    std::vector<const ParamSpec*> out;
    for (const ParamSpec& s : paramTable())
        if (s.derivable ? p.isSet(s.id) : reportParamText(p, s) != reportParamText(defaults, s)) out.push_back(&s);
    return out;
}

QString reportLaneTitle(MainWindow& window, const std::vector<Scenario>& lanes, int lane) {
    const Scenario& s = lanes[static_cast<std::size_t>(lane)];
    const ScenarioSession& session = window.session();
    const Scenario& source = session.laneSource(lane);
    // lanes B and C run their source on lane A's sea: that alone is no modification
    const Params reference = lane == 0 ? source.params : onTheSeaOf(source.params, lanes.front().params);
    const bool modified = !changedKeys(s.params, reference).empty() || (lane == 0 && window.document().eventsModified());
    const QString id = qstr(s.id);
    return modified ? QStringLiteral("%1 (modified)").arg(id) : id;
}

std::pair<double, double> reportChartRange(MainWindow& window, const Scenario& laneA, const ReportOptions& o) {
    const RunStore& store = window.controller().runStore(0);
    if (store.empty()) return {0.0, 0.0};
    const double first = store.firstTime(), last = store.lastTime();
    double t0 = o.chartFrom, t1 = o.chartTo;
    if (std::isnan(t0)) t0 = laneA.params[P::t_win0];
    if (std::isnan(t1)) t1 = laneA.params[P::t_end];
    t0 = std::max(t0, first);
    t1 = std::min(t1, last);
    if (!(t1 > t0)) return {first, last};
    return {t0, t1};
}

std::vector<Scenario> reportLanes(const MainWindow& window) {
    std::vector<Scenario> sc;
    for (int l = 0; l < std::max(1, window.laneCount()); ++l) sc.push_back(window.laneScenario(l));
    return sc;
}

QStringList reportInputs(MainWindow& window) { return window.session().laneFiles(); }

ReportDocument buildRunReport(MainWindow& window, const std::vector<Scenario>& sc, const std::vector<LaneKpis>& kpis,
                              const ReportOptions& options, RunReportTimings* timings) {
    QElapsedTimer clock;
    clock.start();
    SimController& ctl = window.controller();
    const int lanes = static_cast<int>(sc.size());
    const Scenario& a = sc.front();
    std::vector<QString> titles;
    for (int l = 0; l < lanes; ++l) titles.push_back(reportLaneTitle(window, sc, l));

    ReportDocument doc(QStringLiteral("HeaveLab run report \u2014 %1").arg(titles.front()));
    doc.setCreator(QStringLiteral("HeaveLab %1 (%2)").arg(buildVersion(), gitRevision()));
    doc.setFooter(QStringLiteral("HeaveLab %1, revision %2").arg(buildVersion(), gitRevision()));
    doc.addHeading(doc.title(), 0);
    if (!a.title.empty()) doc.addParagraph(qstr(a.title));
    const RunStore& storeA = ctl.runStore(0);
    const auto [c0, c1] = reportChartRange(window, a, options);
    const MetricWindow w = metricWindow(a.params);
    const double dt = a.params[P::dt_out];
    const QString file = window.document().filePath();
    std::vector<std::pair<QString, QString>> about{
        {QStringLiteral("Date"), doc.date().toString(Qt::ISODate)},
        {QStringLiteral("HeaveLab version"), buildVersion()},
        {QStringLiteral("Git revision"), gitRevision()},
        {QStringLiteral("Scenario"), titles.front()},
        {QStringLiteral("Scenario file"), file.isEmpty() ? QStringLiteral("none (built in)") : file},
        {QStringLiteral("Run recorded"),
         storeA.empty() ? QStringLiteral("nothing yet")
                        : QStringLiteral("0 \u2013 %1 s").arg(reportNumber(storeA.lastTime()))},
        {QStringLiteral("KPIs"),
         QStringLiteral("each lane run again from t = 0 to t_end = %1 s as heavelab-cli run does; "
                        "metric window %2 \u2013 %3 s")
             .arg(reportNumber(a.params[P::t_end]), reportNumber(static_cast<double>(w.k0) * dt),
                  reportNumber(static_cast<double>(w.k1) * dt))},
    };
    for (int l = 0; l < lanes; ++l) {
        const Scenario& s = sc[static_cast<std::size_t>(l)];
        about.emplace_back(QStringLiteral("Lane %1").arg(laneName(l)),
                           s.title.empty() || qstr(s.title) == titles[static_cast<std::size_t>(l)]
                               ? titles[static_cast<std::size_t>(l)]
                           : qstr(s.title).startsWith(titles[static_cast<std::size_t>(l)])  // "I1 — ..." names itself
                               ? qstr(s.title)
                               : QStringLiteral("%1: %2").arg(titles[static_cast<std::size_t>(l)], qstr(s.title)));
    }
    doc.addKeyValueTable(about);
    if (lanes > 1) {
        QStringList others;
        for (int l = 1; l < lanes; ++l) others << laneName(l);
        doc.addParagraph(QStringLiteral("%1 %2 on lane A's sea (heave input, t_end, metric window, dt_out)%3, as "
                                        "heavelab-cli compare.")
                             .arg(lanes == 2 ? QStringLiteral("Lane B") : QStringLiteral("Lanes ") + others.join(QStringLiteral(" and ")),
                                  lanes == 2 ? QStringLiteral("runs") : QStringLiteral("run"),
                                  sc[0].events.empty() ? QString() : QStringLiteral(", with lane A's timed events")));
    }
    addNotes(doc, options.notes);

    // what was changed against the defaults, per lane
    doc.addHeading(QStringLiteral("Changed against the defaults"), 1);
    for (int l = 0; l < lanes; ++l) {
        const Scenario& s = sc[static_cast<std::size_t>(l)];
        std::vector<QStringList> rows;
        for (const ParamSpec* spec : changedFromDefaults(s.params))
            rows.push_back({qstr(spec->key), reportParamText(s.params, *spec), paramDefaultText(*spec), qstr(spec->unit)});
        const QString cap = QStringLiteral("Lane %1 (%2): %3 %4 from the defaults")
                                .arg(laneName(l), titles[static_cast<std::size_t>(l)])
                                .arg(rows.size())
                                .arg(rows.size() == 1 ? QStringLiteral("key differs") : QStringLiteral("keys differ"));
        if (rows.empty()) doc.addParagraph(cap);
        else doc.addTable({QStringLiteral("key"), QStringLiteral("value"), QStringLiteral("default"), QStringLiteral("unit")},
                          std::move(rows), cap, {false, true, true, false});
        if (l == 0 && !s.events.empty())
            doc.addParagraph(s.events.size() == 1 ? QStringLiteral("Lane A's scenario has 1 timed event (applied in the KPI run).")
                                                  : QStringLiteral("Lane A's scenario has %1 timed events (applied in the KPI run).")
                                                        .arg(s.events.size()));
    }

    // the four live charts over the chosen range
    doc.addHeading(QStringLiteral("Charts"), 1);
    PlotPanel* plot = window.plotPanel();
    if (storeA.empty() || plot == nullptr) {
        doc.addParagraph(QStringLiteral("No run recorded yet: no charts."));
    } else {
        const QSize size = plot->chartsSize();
        const double bodyMm = 210.0 - 2 * ReportDocument::kPageMarginMm;
        const double heightMm = std::min(200.0, size.isEmpty() ? 150.0 : bodyMm * size.height() / size.width());
        const double t0 = c0, t1 = c1;
        doc.addPainting(
            [plot, t0, t1](QPainter& p, const QRectF& target) {
                // the live view is left as it was: follow mode or its window
                const bool follow = plot->followLive();
                const double v0 = plot->viewStart(), v1 = plot->viewEnd();
                plot->setView(t0, std::max(t1, t0 + PlotPanel::kMinViewSpan));
                plot->refreshNow();
                // Qt Charts lays out a new tick interval on its next layout pass, the range at
                // once: without the pass the chosen range is drawn with the live view's ticks
                settle();
                plot->renderCharts(p, fitted(target, QSizeF(plot->chartsSize())));
                if (follow) plot->setFollowLive(true);
                else plot->setView(v0, v1);
                plot->refreshNow();
            },
            heightMm,
            QStringLiteral("The live charts, %1 \u2013 %2 s%3").arg(reportNumber(t0), reportNumber(t1),
                                                                    lanes > 2 ? QStringLiteral(" (A solid, B dashed, C dotted)")
                                                                    : lanes > 1 ? QStringLiteral(" (A solid, B dashed)")
                                                                              : QString()));
    }

    // KPIs: the CLI's runs, computed by the ReportKpiJob, side by side
    doc.addHeading(QStringLiteral("KPIs"), 1);
    addKpiComparison(doc, sc, kpis, titles);
    addSweepSection(doc, window.findChild<SweepView*>(), sc);
    addOperabilitySection(doc, window.findChild<OperabilityView*>(), sc);

    // frequency response and modes
    doc.addHeading(QStringLiteral("Frequency response and modes"), 1);
    std::vector<Params> lp;
    for (const Scenario& s : sc) lp.push_back(s.params);
    doc.addPainting(
        [lp](QPainter& p, const QRectF& target) {
            BodePanel panel;
            panel.setAttribute(Qt::WA_DontShowOnScreen);
            panel.setLaneCount(static_cast<int>(lp.size()));
            for (std::size_t l = 0; l < lp.size(); ++l) panel.setParams(static_cast<int>(l), lp[l]);
            panel.resize(900, 620);
            panel.show();
            settle();
            const QRectF mag = panel.magnitudeChart()->geometry(), ph = panel.phaseChart()->geometry();
            const double h = mag.height() + ph.height();
            const QRectF r = fitted(target, QSizeF(mag.width(), h));
            const double split = r.height() * mag.height() / h;
            panel.magnitudeChart()->renderTo(p, QRectF(r.left(), r.top(), r.width(), split));
            panel.phaseChart()->renderTo(p, QRectF(r.left(), r.top() + split, r.width(), r.height() - split));
        },
        120,
        QStringLiteral("Small-signal frequency response from vessel heave x1 (magnitude in dB re 1 SI unit per m, "
                       "phase in degrees; dotted: lane A's natural frequencies)"));
    for (int l = 0; l < lanes; ++l) {
        const Scenario& s = sc[static_cast<std::size_t>(l)];
        const QString cap = QStringLiteral("Modes of lane %1 (%2); shape = displacement, max |.| = 1")
                                .arg(laneName(l), titles[static_cast<std::size_t>(l)]);
        try {
            const ModalResult r = calcModes(s.params);
            QStringList header{QStringLiteral("mode"), QStringLiteral("f_n [Hz]"), QStringLiteral("zeta")};
            for (const auto& n : r.dofNames) header << qstr(n);
            std::vector<QStringList> rows;
            for (std::size_t i = 0; i < r.modes.size(); ++i) {
                const Mode& m = r.modes[i];
                QStringList row{QString::number(i + 1), reportNumber(m.freqHz), fixed(m.damping, "%.4f")};
                for (double v : m.shape) row << fixed(v, "%+.4f");
                rows.push_back(row);
            }
            doc.addTable(header, std::move(rows), cap, std::vector<bool>(static_cast<std::size_t>(header.size()), true));
            if (s.params.flag(P::sub_on))
                doc.addParagraph(QStringLiteral("Impedance sub local frequency, eq. (10): omega_bs = %1 rad/s (%2 Hz)")
                                     .arg(reportNumber(r.omegaBs), reportNumber(r.omegaBs / (2 * M_PI))));
        } catch (const std::exception& e) {
            doc.addParagraph(QStringLiteral("%1: no modes: %2").arg(cap, shortMessage(e.what())));
        }
    }

    // the full parameter table
    doc.addPageBreak();
    doc.addHeading(QStringLiteral("Parameters"), 1);
    QStringList header{QStringLiteral("key")};
    for (int l = 0; l < lanes; ++l) header << (lanes > 1 ? QStringLiteral("value %1").arg(laneName(l)) : QStringLiteral("value"));
    header << QStringLiteral("unit") << QStringLiteral("default");
    std::vector<QStringList> rows;
    for (const ParamSpec& spec : paramTable()) {
        QStringList row{qstr(spec.key)};
        for (const Scenario& s : sc) row << reportParamText(s.params, spec);
        row << qstr(spec.unit) << paramDefaultText(spec);
        rows.push_back(row);
    }
    std::vector<bool> right(static_cast<std::size_t>(header.size()), true);
    right.front() = false;
    right[right.size() - 2] = false;
    doc.addTable(header, std::move(rows), QString(), right);

    if (timings != nullptr) timings->buildMs = timings->metricsMs + msSince(clock);
    return doc;
}

QString writeRunReport(MainWindow& window, const QString& path, const std::vector<Scenario>& lanes,
                       const std::vector<LaneKpis>& kpis, const ReportOptions& options, RunReportTimings* timings) {
    RunReportTimings local;
    RunReportTimings& t = timings != nullptr ? *timings : local;
    const QString refused = reportTargetError(path, reportInputs(window));
    if (!refused.isEmpty()) return refused;
    window.plotPanel()->refreshNow();
    const ReportDocument doc = buildRunReport(window, lanes, kpis, options, &t);
    QElapsedTimer clock;
    clock.start();
    const QString err = writeReportPdf(doc, path, reportInputs(window), &t.pages);
    t.renderMs = msSince(clock);
    if (err.isEmpty()) {
        const QFileInfo info(path);
        t.bytes = info.size();
    }
    return err;
}

QString writeRunReport(MainWindow& window, const QString& path, RunReportTimings* timings, const ReportOptions& options) {
    const QString refused = reportTargetError(path, reportInputs(window));
    if (!refused.isEmpty()) return refused;
    const std::vector<Scenario> lanes = reportLanes(window);
    ReportKpiJob job;
    QEventLoop loop;
    QObject::connect(&job, &ReportKpiJob::finished, &loop, &QEventLoop::quit);
    job.start(lanes);
    loop.exec(QEventLoop::ExcludeUserInputEvents);
    RunReportTimings local;
    RunReportTimings& t = timings != nullptr ? *timings : local;
    t.metricsMs = job.elapsedMs();
    return writeRunReport(window, path, lanes, job.results(), options, &t);
}

}  // namespace heavelab::ui
