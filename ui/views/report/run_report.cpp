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

#include "model/analysis/metric_text.h"
#include "model/analysis/modal.h"
#include "ui/session/messages.h"
#include "ui/session/run_store.h"
#include "ui/session/scenario_session.h"
#include "ui/session/sim_controller.h"
#include "ui/views/bode_panel.h"
#include "ui/views/charts/bode_chart.h"
#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "ui/views/unit_system.h"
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

QString paramValueText(const Params& p, const ParamSpec& spec) {
    if (spec.derivable && !p.isSet(spec.id)) return QStringLiteral("derived");
    const double v = p[spec.id];
    if (spec.kind == ParamKind::kChoice) {
        const auto choices = paramChoices(spec.id);
        const auto i = static_cast<std::size_t>(v);
        return i < choices.size() ? qstr(choices[i]) : qstr(formatValue(v));
    }
    if (spec.kind == ParamKind::kBool) return v != 0.0 ? QStringLiteral("true") : QStringLiteral("false");
    return qstr(formatValue(v));
}

QString paramDefaultText(const ParamSpec& spec) {
    if (spec.derivable) return QStringLiteral("derived");
    return paramValueText(Params(), spec);
}

std::vector<const ParamSpec*> changedFromDefaults(const Params& p) {
    const Params defaults;
    std::vector<const ParamSpec*> out;
    for (const ParamSpec& s : paramTable())
        // a derivable key is changed when given (its default is "computed")
        if (s.derivable ? p.isSet(s.id) : p[s.id] != defaults[s.id]) out.push_back(&s);
    return out;
}

std::vector<Scenario> reportLanes(const MainWindow& window) {
    std::vector<Scenario> sc;
    for (int l = 0; l < std::max(1, window.laneCount()); ++l) sc.push_back(window.laneScenario(l));
    return sc;
}

QStringList reportInputs(MainWindow& window) { return window.session().laneFiles(); }

ReportDocument buildRunReport(MainWindow& window, const std::vector<Scenario>& sc, const std::vector<LaneKpis>& kpis,
                              RunReportTimings* timings) {
    QElapsedTimer clock;
    clock.start();
    SimController& ctl = window.controller();
    const int lanes = static_cast<int>(sc.size());
    const Scenario& a = sc.front();
    const QString aName = qstr(a.title.empty() ? a.id : a.title);

    ReportDocument doc(QStringLiteral("HeaveLab run report \u2014 %1").arg(qstr(a.id)));
    doc.setCreator(QStringLiteral("HeaveLab %1 (%2)").arg(buildVersion(),
                                                            gitRevision()));
    doc.setFooter(QStringLiteral("HeaveLab %1, revision %2").arg(buildVersion(),
                                                                   gitRevision()));
    doc.addHeading(doc.title(), 0);
    doc.addParagraph(aName);
    const RunStore& storeA = ctl.runStore(0);
    const double shown = storeA.empty() ? 0.0 : storeA.lastTime();
    const MetricWindow w = metricWindow(a.params);
    const double dt = a.params[P::dt_out];
    std::vector<std::pair<QString, QString>> about{
        {QStringLiteral("Date"), doc.date().toString(Qt::ISODate)},
        {QStringLiteral("HeaveLab version"), buildVersion()},
        {QStringLiteral("Git revision"), gitRevision()},
        {QStringLiteral("Scenario"), qstr(a.id)},
        {QStringLiteral("Scenario file"),
         window.document().filePath().isEmpty() ? QStringLiteral("(preset)") : window.document().filePath()},
        {QStringLiteral("Run shown in the charts"), QStringLiteral("0 \u2013 %1 s").arg(qstr(formatValue(shown)))},
        {QStringLiteral("KPIs"),
         QStringLiteral("each lane run again from t = 0 to t_end = %1 s as heavelab-cli run does; "
                        "metric window [%2, %3) s")
             .arg(qstr(formatValue(a.params[P::t_end])), qstr(formatValue(static_cast<double>(w.k0) * dt)),
                  qstr(formatValue(static_cast<double>(w.k1) * dt)))},
    };
    for (int l = 0; l < lanes; ++l)
        about.emplace_back(QStringLiteral("Lane %1").arg(laneName(l)),
                           qstr(sc[static_cast<std::size_t>(l)].title.empty() ? sc[static_cast<std::size_t>(l)].id
                                                                               : sc[static_cast<std::size_t>(l)].title));
    doc.addKeyValueTable(about);
    if (lanes > 1)
        doc.addParagraph(QStringLiteral("Lanes B and C run on lane A's sea (heave input, t_end, metric window, "
                                        "dt_out), without events, as heavelab-cli compare."));

    // what was changed against the defaults, per lane
    doc.addHeading(QStringLiteral("Changed against the defaults"), 1);
    for (int l = 0; l < lanes; ++l) {
        const Scenario& s = sc[static_cast<std::size_t>(l)];
        std::vector<QStringList> rows;
        for (const ParamSpec* spec : changedFromDefaults(s.params))
            rows.push_back({qstr(spec->key), paramValueText(s.params, *spec), paramDefaultText(*spec), qstr(spec->unit)});
        const QString cap = QStringLiteral("Lane %1 (%2): %3 keys differ from the defaults")
                                .arg(laneName(l), qstr(s.id))
                                .arg(rows.size());
        if (rows.empty()) doc.addParagraph(cap);
        else doc.addTable({QStringLiteral("key"), QStringLiteral("value"), QStringLiteral("default"), QStringLiteral("unit")},
                          std::move(rows), cap, {false, true, true, false});
        if (l == 0 && !s.events.empty())
            doc.addParagraph(QStringLiteral("Lane A's scenario has %1 timed events (applied in the KPI run).")
                                 .arg(s.events.size()));
    }

    // the four live charts over the whole recorded run
    doc.addHeading(QStringLiteral("Charts"), 1);
    PlotPanel* plot = window.plotPanel();
    if (storeA.empty() || plot == nullptr) {
        doc.addParagraph(QStringLiteral("No run recorded yet: no charts."));
    } else {
        const QSize size = plot->chartsSize();
        const double bodyMm = 210.0 - 2 * ReportDocument::kPageMarginMm;
        const double heightMm = std::min(200.0, size.isEmpty() ? 150.0 : bodyMm * size.height() / size.width());
        const double t0 = storeA.firstTime(), t1 = storeA.lastTime();
        doc.addPainting(
            [plot, t0, t1](QPainter& p, const QRectF& target) {
                // the live view is left as it was: follow mode or its window
                const bool follow = plot->followLive();
                const double v0 = plot->viewStart(), v1 = plot->viewEnd();
                plot->setView(t0, std::max(t1, t0 + PlotPanel::kMinViewSpan));
                plot->refreshNow();
                plot->renderCharts(p, fitted(target, QSizeF(plot->chartsSize())));
                if (follow) plot->setFollowLive(true);
                else plot->setView(v0, v1);
                plot->refreshNow();
            },
            heightMm,
            QStringLiteral("The live charts, %1 \u2013 %2 s%3").arg(qstr(formatValue(t0)), qstr(formatValue(t1)),
                                                                    lanes > 1 ? QStringLiteral(" (A solid, B dashed, C dotted)")
                                                                              : QString()));
    }

    // KPIs: the CLI's numbers, computed by the ReportKpiJob
    doc.addHeading(QStringLiteral("KPIs of each lane"), 1);
    for (int l = 0; l < lanes; ++l) {
        const Scenario& s = sc[static_cast<std::size_t>(l)];
        const QString cap = QStringLiteral("Lane %1 (%2)").arg(laneName(l), qstr(s.id));
        const LaneKpis& k = kpis[static_cast<std::size_t>(l)];
        if (!k.error.isEmpty()) {
            doc.addParagraph(QStringLiteral("%1: no KPIs: %2").arg(cap, k.error));
            continue;
        }
        // the CLI's text (SI, the unit in the name) and, outside SI, the value in the window's units
        const bool convert = currentUnitSystem() != UnitSystem::kSi;
        std::vector<QStringList> rows;
        for (const auto& [name, value] : k.metrics) {
            QStringList row{qstr(name), qstr(metricText(value))};
            if (convert) {
                const ShownMetric m = shownMetric(name, value, 3);
                row << (m.unit.isEmpty() ? QString() : QStringLiteral("%1 %2").arg(m.value, 0, 'f', m.decimals).arg(m.unit));
            }
            rows.push_back(row);
        }
        QStringList header{QStringLiteral("metric"), QStringLiteral("value")};
        if (convert) header << unitSystemName(currentUnitSystem());
        doc.addTable(header, std::move(rows), cap, convert ? std::vector<bool>{false, true, true} : std::vector<bool>{false, true});
    }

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
                                .arg(laneName(l), qstr(s.id));
        try {
            const ModalResult r = calcModes(s.params);
            QStringList header{QStringLiteral("mode"), QStringLiteral("f_n [Hz]"), QStringLiteral("zeta")};
            for (const auto& n : r.dofNames) header << qstr(n);
            std::vector<QStringList> rows;
            for (std::size_t i = 0; i < r.modes.size(); ++i) {
                const Mode& m = r.modes[i];
                QStringList row{QString::number(i + 1), fixed(m.freqHz, "%.4f"), fixed(m.damping, "%.4f")};
                for (double v : m.shape) row << fixed(v, "%+.4f");
                rows.push_back(row);
            }
            doc.addTable(header, std::move(rows), cap, std::vector<bool>(static_cast<std::size_t>(header.size()), true));
            if (s.params.flag(P::sub_on))
                doc.addParagraph(QStringLiteral("Impedance sub local frequency, eq. (10): omega_bs = %1 rad/s (%2 Hz)")
                                     .arg(fixed(r.omegaBs, "%.4f"), fixed(r.omegaBs / (2 * M_PI), "%.4f")));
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
        for (const Scenario& s : sc) row << paramValueText(s.params, spec);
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
                       const std::vector<LaneKpis>& kpis, RunReportTimings* timings) {
    RunReportTimings local;
    RunReportTimings& t = timings != nullptr ? *timings : local;
    const QString refused = reportTargetError(path, reportInputs(window));
    if (!refused.isEmpty()) return refused;
    window.plotPanel()->refreshNow();
    const ReportDocument doc = buildRunReport(window, lanes, kpis, &t);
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

QString writeRunReport(MainWindow& window, const QString& path, RunReportTimings* timings) {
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
    return writeRunReport(window, path, lanes, job.results(), &t);
}

}  // namespace heavelab::ui
