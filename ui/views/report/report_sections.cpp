#include "ui/views/report/report_sections.h"

#include "model/study/operable_fraction.h"

#include <QPainter>
#include <QWidget>

#include <algorithm>
#include <cmath>

#include "model/run/lanes.h"
#include "model/study/operability.h"
#include "ui/session/messages.h"
#include "ui/session/session_types.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/kpi_catalog.h"
#include "ui/views/study/heat_map.h"
#include "ui/views/study/operability_view.h"
#include "ui/views/study/sweep_plot.h"
#include "ui/views/study/sweep_view.h"

namespace heavelab::ui {
namespace {

constexpr std::size_t kMaxSweepRows = 200;  // a longer sweep: its CSV export has every case

// A study's results stand for a lane only if the lane still runs what the study ran: the same
// parameters and events (titles and file names aside).
bool sameRunInputs(const Scenario& ran, const Scenario& now) { return ran.params == now.params && ran.events == now.events; }

QString runName(const Scenario& s) {
    const QString id = s.id.empty() ? QStringLiteral("an unnamed scenario") : qstr(s.id);
    return s.title.empty() || s.title == s.id ? id : QStringLiteral("%1 (%2)").arg(id, qstr(s.title));
}

// Why a study of `what` is left out: the scenario it ran on, and what the lane runs now.
QString notShownText(const QString& what, const Scenario& ran, const Scenario* now) {
    QString why;
    if (now == nullptr) why = QStringLiteral("that lane is closed");
    else if (now->id == ran.id) why = QStringLiteral("its parameters or events have changed since");
    else why = QStringLiteral("it now runs %1").arg(runName(*now));
    return QStringLiteral("Not shown: the %1 in the window was run on %2, and %3. Run it again to have it in the report.")
        .arg(what, runName(ran), why);
}

const double* metricValue(const MetricList& m, const char* name) {
    for (const auto& [k, v] : m)
        if (k == name) return &v;
    return nullptr;
}

// A KPI's shown value (metric x factor): a count as a whole number, else reportNumber.
QString kpiValueText(const KpiDef& def, double shown) {
    return def.decimals == 0 && std::isfinite(shown) ? QString::number(std::llround(shown)) : reportNumber(shown);
}

// "+1.234 kN (+5.6 %)"; "0" where both lanes print alike
QString differenceText(double a, double v, const KpiDef& def) {
    if (!std::isfinite(a) || !std::isfinite(v)) return QStringLiteral("\u2013");
    const double d = kpiShown(def.metric, v) - kpiShown(def.metric, a);
    if (kpiValueText(def, kpiShown(def.metric, v)) == kpiValueText(def, kpiShown(def.metric, a))) return QStringLiteral("0");
    const QString u = kpiUnit(def.metric);
    const QString unit = u.isEmpty() ? QString() : QLatin1Char(' ') + u;
    QString t = (d > 0 ? QStringLiteral("+") : QString()) + kpiValueText(def, d) + unit;
    if (a != 0.0) {
        const double pct = 100.0 * (v - a) / std::abs(a);
        t += QStringLiteral(" (%1%2 %)").arg(pct > 0 ? QStringLiteral("+") : QString(), significantText(pct, 3));
    }
    return t;
}

}  // namespace

QString reportNumber(double v) { return significantText(v, 4); }

QString reportParamText(const Params& p, const ParamSpec& spec) {
    if (spec.derivable && !p.isSet(spec.id)) return QStringLiteral("derived");
    const double v = p[spec.id];
    if (spec.kind == ParamKind::kChoice) {
        const auto choices = paramChoices(spec.id);
        const auto i = static_cast<std::size_t>(v);
        return i < choices.size() ? qstr(choices[i]) : QString::number(v, 'g', 6);
    }
    if (spec.kind == ParamKind::kBool) return v != 0.0 ? QStringLiteral("true") : QStringLiteral("false");
    return QString::number(v, 'g', 6);
}

std::vector<const ParamSpec*> changedKeys(const Params& p, const Params& reference) {
    std::vector<const ParamSpec*> out;
    for (const ParamSpec& s : paramTable())
        if (reportParamText(p, s) != reportParamText(reference, s)) out.push_back(&s);
    return out;
}

void addKpiComparison(ReportDocument& doc, const std::vector<Scenario>& lanes, const std::vector<LaneKpis>& kpis,
                      const std::vector<QString>& laneLabels) {
    const std::size_t n = lanes.size();
    QStringList header{QStringLiteral("KPI")};
    QStringList diffs;
    for (std::size_t l = 0; l < n; ++l) header << QStringLiteral("%1: %2").arg(laneName(static_cast<int>(l)), laneLabels[l]);
    for (std::size_t l = 1; l < n; ++l) diffs << QStringLiteral("%1 \u2212 A").arg(laneName(static_cast<int>(l)));
    header << diffs;
    std::vector<QStringList> rows;
    for (const KpiDef& def : kpiTable()) {
        std::vector<const double*> v(n);
        bool any = false;
        for (std::size_t l = 0; l < n; ++l) {
            v[l] = kpis[l].error.isEmpty() ? metricValue(kpis[l].metrics, def.metric) : nullptr;
            any = any || v[l] != nullptr;
        }
        if (!any) continue;  // the sub's KPIs when no lane has the sub
        QStringList row{kpiTitle(def.metric)};
        for (std::size_t l = 0; l < n; ++l)
            row << (v[l] != nullptr ? kpiValueText(def, kpiShown(def.metric, *v[l])) : QStringLiteral("\u2013"));
        for (std::size_t l = 1; l < n; ++l)
            row << (v[0] != nullptr && v[l] != nullptr ? differenceText(*v[0], *v[l], def) : QStringLiteral("\u2013"));
        rows.push_back(row);
    }
    std::vector<bool> right(static_cast<std::size_t>(header.size()), true);
    right.front() = false;
    doc.addTable(header, std::move(rows),
                 n > 1 ? QStringLiteral("KPIs over the metric window; %1 in the KPI's unit and in % of A")
                             .arg(diffs.join(QStringLiteral(" and ")))
                       : QStringLiteral("KPIs over the metric window"),
                 right);
    for (std::size_t l = 0; l < n; ++l)
        if (!kpis[l].error.isEmpty())
            doc.addParagraph(QStringLiteral("Lane %1: no KPIs: %2").arg(laneName(static_cast<int>(l)), kpis[l].error));
}

void addSweepSection(ReportDocument& doc, SweepView* sweep, const std::vector<Scenario>& lanes) {
    if (sweep == nullptr || sweep->finishedCount() == 0) return;
    const study::Sweep& s = sweep->sweep();
    const std::string metric = sweep->kpi().toStdString();
    doc.addHeading(QStringLiteral("Sweep"), 1);
    if (lanes.empty() || !sameRunInputs(sweep->baseScenario(), lanes.front())) {
        doc.addParagraph(notShownText(QStringLiteral("sweep (on lane A)"), sweep->baseScenario(),
                                      lanes.empty() ? nullptr : &lanes.front()));
        return;
    }
    QStringList axes;
    for (const study::SweepAxis& a : s.axes)
        axes << QStringLiteral("%1 [%2], %3 values").arg(qstr(a.spec->key), qstr(a.spec->unit)).arg(a.size());
    doc.addParagraph(QStringLiteral("On lane A's scenario: %1; %2 of %3 cases ran. Shown: %4.")
                         .arg(axes.join(QStringLiteral(" by ")))
                         .arg(sweep->finishedCount())
                         .arg(s.caseCount())
                         .arg(kpiTitle(metric)));
    QWidget* picture = s.axes.size() == 2 ? static_cast<QWidget*>(sweep->heatMap()) : sweep->lineChart();
    const QSize size = picture->size().isEmpty() ? QSize(900, 500) : picture->size();
    doc.addPainting(
        [sweep, two = s.axes.size() == 2, size](QPainter& p, const QRectF& target) {
            const double k = std::min(target.width() / size.width(), target.height() / size.height());
            const QRectF r(target.topLeft(), QSizeF(size.width() * k, size.height() * k));
            if (two) sweep->heatMap()->render(p, r);
            else sweep->lineChart()->renderTo(p, r);
        },
        90);
    QStringList header{QStringLiteral("case")};
    for (const study::SweepAxis& a : s.axes) header << QStringLiteral("%1 [%2]").arg(qstr(a.spec->key), qstr(a.spec->unit));
    header << kpiTitle(metric);
    std::vector<QStringList> rows;
    const auto& results = sweep->results();
    std::vector<QStringList> values;
    for (const study::SweepAxis& a : s.axes) values.push_back(axisValueTexts(a));
    for (std::size_t i = 0; i < results.size() && rows.size() < kMaxSweepRows; ++i) {
        if (!results[i]) continue;
        QStringList row{QString::number(i)};
        const std::vector<std::size_t> c = s.coordinates(i);
        for (std::size_t a = 0; a < s.axes.size(); ++a) row << values[a].value(static_cast<qsizetype>(c[a]));
        const double v = sweep->kpiOf(i);
        row << (std::isfinite(v) ? reportNumber(kpiShown(metric, v)) : QStringLiteral("failed"));
        rows.push_back(row);
    }
    const std::size_t shown = rows.size();
    doc.addTable(header, std::move(rows),
                 shown < sweep->finishedCount()
                     ? QStringLiteral("The first %1 of %2 finished cases (the sweep's CSV export has every case)")
                           .arg(shown)
                           .arg(sweep->finishedCount())
                     : QString(),
                 std::vector<bool>(static_cast<std::size_t>(header.size()), true));
}

void addOperabilitySection(ReportDocument& doc, const OperabilityView* operability, const std::vector<Scenario>& lanes) {
    if (operability == nullptr) return;
    bool headed = false;
    for (int l = 0; l < operability->studyCount(); ++l) {
        if (operability->finishedCases(l) == 0) continue;
        if (!headed) doc.addHeading(QStringLiteral("Operability"), 1);
        headed = true;
        const Scenario& ran = operability->scenario(l);
        const auto lane = static_cast<std::size_t>(l);
        if (lane >= lanes.size() || !sameRunInputs(ran, lanes[lane])) {
            doc.addParagraph(notShownText(QStringLiteral("operability study of lane %1").arg(laneName(l)), ran,
                                          lane < lanes.size() ? &lanes[lane] : nullptr));
            continue;
        }
        const study::OperabilityStudy& st = operability->study(l);
        const std::string metric = st.criterion.kpi;
        const KpiDef* def = findKpi(metric);
        const QString u = kpiUnit(metric);
        const QString unit = u.isEmpty() ? QString() : QLatin1Char(' ') + u;
        const std::vector<study::CellSummary> cells = operability->cells(l);
        std::size_t pass = 0, done = 0;
        std::vector<QStringList> rows;
        QStringList header{QStringLiteral("Hs [m] \\ Tp [s]")};
        for (double tp : st.tp) header << significantText(tp, 4);
        // each cell where its (Hs, Tp) is: a scatter diagram runs only the cells that occur
        std::vector<const study::CellSummary*> at(st.hs.size() * st.tp.size(), nullptr);
        for (const study::CellSummary& c : cells) {
            const auto h = std::find(st.hs.begin(), st.hs.end(), c.hs) - st.hs.begin();
            const auto t = std::find(st.tp.begin(), st.tp.end(), c.tp) - st.tp.begin();
            if (h < static_cast<std::ptrdiff_t>(st.hs.size()) && t < static_cast<std::ptrdiff_t>(st.tp.size()))
                at[static_cast<std::size_t>(h) * st.tp.size() + static_cast<std::size_t>(t)] = &c;
        }
        for (std::size_t h = 0; h < st.hs.size(); ++h) {
            QStringList row{significantText(st.hs[h], 4)};
            for (std::size_t t = 0; t < st.tp.size(); ++t) {
                const study::CellSummary* cell = at[h * st.tp.size() + t];
                if (cell == nullptr || (!cell->worst && cell->failedRuns == 0)) {
                    row << QStringLiteral("\u2013");
                    continue;
                }
                const study::CellSummary& c = *cell;
                ++done;
                pass += c.pass ? 1 : 0;
                row << (c.worst ? QStringLiteral("%1 %2").arg(c.pass ? QStringLiteral("PASS") : QStringLiteral("FAIL"),
                                                            reportNumber(kpiShown(metric, *c.worst)))
                                : QStringLiteral("FAIL (%1 failed)").arg(c.failedRuns));
            }
            rows.push_back(row);
        }
        doc.addTable(header, std::move(rows),
                     QStringLiteral("Lane %1: %2 %3 %4%5, worst of %6 per cell; %7 of %8 cells pass")
                         .arg(laneName(l), def != nullptr ? QString::fromUtf8(def->label) : qstr(metric),
                              st.criterion.atMost ? QStringLiteral("\u2264") : QStringLiteral("\u2265"),
                              reportNumber(kpiShown(metric, st.criterion.value)), unit)
                         .arg(st.seeds == 1 ? QStringLiteral("1 seed") : QStringLiteral("%1 seeds").arg(st.seeds))
                         .arg(pass)
                         .arg(done),
                     std::vector<bool>(static_cast<std::size_t>(header.size()), true));
        if (st.fromScatter()) {
            const study::OperableFraction f = study::operableFraction(st, cells);
            QString text = QStringLiteral("Lane %1: operable fraction %2 (%3 days a year) of the scatter diagram's sea states")
                               .arg(laneName(l), significantText(f.fraction, 4), significantText(f.fraction * study::kDaysPerYear, 4));
            if (!f.exact())
                text += QStringLiteral("; at most %1 (%2 days a year) with the sea states not run or not decided")
                            .arg(significantText(f.upper(), 4), significantText(f.upper() * study::kDaysPerYear, 4));
            doc.addParagraph(text + QLatin1Char('.'));
        }
    }
}

void addNotes(ReportDocument& doc, const QString& notes) {
    const QString text = notes.trimmed();
    if (text.isEmpty()) return;
    doc.addHeading(QStringLiteral("Notes"), 1);
    for (const QString& para : text.split(QStringLiteral("\n\n"), Qt::SkipEmptyParts)) doc.addParagraph(para.trimmed());
}

}  // namespace heavelab::ui
