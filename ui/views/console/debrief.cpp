#include "ui/views/console/debrief.h"


#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "model/physics/signal_table.h"
#include "ui/session/session_replay.h"
#include "ui/views/report/report_charts.h"
#include "ui/views/report/report_document.h"

namespace heavelab::ui {
namespace {

QString num(double v, int decimals) { return QString::number(v, 'f', decimals); }

struct TimelineRow {
    double t;
    QString source, what, detail;
    bool charts = true;  // a snapshot or a re-scheduled timeline changes nothing to look at
};

// An edit as what it was: a snapshot, a re-scheduled timeline, a fault triggered now, or the
// parameter panel's edit of its keys.
TimelineRow editRow(const SessionEdit& e) {
    const std::string one = e.keys.size() == 1 ? e.keys.front() : std::string();
    if (one == kSessionEditSnapshot) return {e.t, QStringLiteral("instructor"), QStringLiteral("snapshot taken"), {}, false};
    if (one == kSessionEditReschedule)
        return {e.t, QStringLiteral("instructor"), QStringLiteral("timeline re-scheduled"), {}, false};
    if (one == kSessionEditTriggerNow) return {e.t, QStringLiteral("instructor"), QStringLiteral("fault triggered now"), {}};
    QStringList k;
    for (const std::string& s : e.keys) k << QString::fromStdString(s);
    return {e.t, QStringLiteral("live edit"), QStringLiteral("parameter edit"), k.join(QStringLiteral(", "))};
}

}  // namespace

TimeChartSpec debriefLoadChart(const RunStore& store, double t0, double t1, const ReportChartOptions& opt) {
    TimeChartSpec spec = timeChartOfStore(store, {Sig::bit_load}, t0, t1, opt);
    TimeChartSpec hook = timeChartOfStore(store, {Sig::hook_load}, t0, t1, opt);
    const auto named = [](const TimeChartSpec& s) {
        const QString title = s.yTitle[0];
        const qsizetype unit = title.lastIndexOf(QLatin1Char('['));
        return s.lines.empty() ? title : s.lines.front().name + QLatin1Char(' ') + title.mid(unit);
    };
    spec.yTitle[0] = named(spec);
    spec.yTitle[1] = named(hook);
    for (std::size_t i = 0; i < hook.lines.size(); ++i) {
        hook.lines[i].axis = 1;
        spec.lines.push_back(hook.lines[i]);
        spec.points.push_back(std::move(hook.points[i]));
    }
    fitTimeChartAxes(spec);
    return spec;
}

namespace {

QString setText(const ScenarioEvent& e) {
    QStringList parts;
    for (const auto& [id, v] : e.set) parts << QStringLiteral("%1 = %2").arg(QString::fromUtf8(paramSpec(id).key.data(), static_cast<int>(paramSpec(id).key.size())), QString::fromStdString(formatValue(v)));
    return parts.join(QStringLiteral(", "));
}

ReportDocument buildDebrief(const SessionReplay& r) {
    const SessionData& d = r.data();
    const Scenario& sc = d.scenario;
    const QString title = QString::fromStdString(sc.title.empty() ? sc.id : sc.title);
    ReportDocument doc(QStringLiteral("HeaveLab debrief"));
    doc.setHeader(QStringLiteral("HeaveLab debrief \u2014 %1").arg(title), QString());
    doc.setFooter(QStringLiteral("session %1").arg(QString::fromStdString(sc.id)));
    doc.addHeading(QStringLiteral("Debrief: %1").arg(title), 0);
    if (!sc.description.empty()) doc.addParagraph(QString::fromStdString(sc.description));
    const auto person = [](const std::string& s) { return s.empty() ? QStringLiteral("not recorded") : QString::fromStdString(s); };
    doc.addKeyValueTable({{QStringLiteral("Scenario"), QString::fromStdString(sc.id)},
                          {QStringLiteral("Trainee"), person(d.trainee)},
                          {QStringLiteral("Instructor"), person(d.instructor)},
                          {QStringLiteral("Length"), QStringLiteral("%1 s (%2 samples, dt %3 s)").arg(num(r.duration(), 1)).arg(d.rows).arg(d.dt)},
                          {QStringLiteral("Events"), QString::number(sc.events.size())},
                          {QStringLiteral("Trainee actions"), QString::number(d.actions.size())},
                          {QStringLiteral("Re-run"), d.exactRerun() ? QStringLiteral("exact (heavelab-cli run of the session's scenario reproduces the record bit for bit)")
                                                                    : QStringLiteral("close, not exact: %1 change(s) were applied between samples (live edits, snapshots, faults triggered now)").arg(d.edits.size())}});

    // score: the scorer over the whole record (the replay's last console report)
    doc.addHeading(QStringLiteral("Score"), 1);
    const auto& tl = r.consoleTimeline();
    const ScoreSnapshot sc0 = tl.empty() ? ScoreSnapshot{} : tl.back().score;
    if (sc0.valid) {
        doc.addParagraph(QStringLiteral("Score: %1 / 100").arg(num(sc0.score, 1)));
        std::vector<QStringList> rows;
        for (const ScoreLine& l : sc0.rules)
            rows.push_back({l.name, QStringLiteral("%1 %2").arg(l.value, 0, 'g', 4).arg(l.unit).trimmed(),
                            num(l.points, 1), num(l.maxPoints, 0)});
        doc.addTable({QStringLiteral("Rule"), QStringLiteral("Measured"), QStringLiteral("Points"), QStringLiteral("Weight")},
                     std::move(rows), QStringLiteral("Score breakdown"), {false, true, true, true});
    } else {
        doc.addParagraph(QStringLiteral("This session has no score (no scoring rules)."));
    }

    // the event timeline
    std::vector<TimelineRow> rows;
    for (std::size_t i = 0; i < sc.events.size(); ++i)
        rows.push_back({sc.events[i].t, QString::fromStdString(d.eventSources[i]), QString::fromStdString(sc.events[i].label),
                        setText(sc.events[i])});
    for (const SessionEdit& e : d.edits) rows.push_back(editRow(e));
    std::stable_sort(rows.begin(), rows.end(), [](const TimelineRow& a, const TimelineRow& b) { return a.t < b.t; });
    doc.addHeading(QStringLiteral("Event timeline"), 1);
    if (rows.empty()) {
        doc.addParagraph(QStringLiteral("No events, actions or edits in this session."));
    } else {
        std::vector<QStringList> table;
        for (const TimelineRow& row : rows) table.push_back({num(row.t, 3), row.source, row.what, row.detail});
        doc.addTable({QStringLiteral("t [s]"), QStringLiteral("Source"), QStringLiteral("Event"), QStringLiteral("Set")},
                     std::move(table), QStringLiteral("Events of the run, the trainee's actions and live edits"), {true, false, false, false});
    }

    // charts around each event
    ReportChartOptions opt;
    opt.markEdits = true;
    opt.columns = 900;
    const RunStore& store = r.store();
    for (const TimelineRow& row : rows) {
        if (!row.charts) continue;
        const double t0 = std::max(0.0, row.t - kDebriefWindow), t1 = std::min(r.duration(), row.t + kDebriefWindow);
        if (!(t1 > t0)) continue;
        doc.addHeading(QStringLiteral("t = %1 s: %2").arg(num(row.t, 2), row.what), 2);
        doc.addChart(debriefLoadChart(store, t0, t1, opt),
                     QStringLiteral("Bit load and hook load around \u201c%1\u201d").arg(row.what), 55);
        doc.addChart(timeChartOfStore(store, {Sig::stroke, Sig::rope_load}, t0, t1, opt),
                     QStringLiteral("Stroke and rope load around \u201c%1\u201d").arg(row.what), 55);
    }
    if (rows.empty() && r.duration() > 0) {
        doc.addHeading(QStringLiteral("The whole session"), 2);
        doc.addChart(debriefLoadChart(store, 0, r.duration(), opt), QStringLiteral("Bit load and hook load"), 60);
    }
    return doc;
}

}  // namespace

QString writeDebriefPdf(const SessionReplay& replay, const QString& path, const QStringList& inputs) {
    return writeReportPdf(buildDebrief(replay), path, inputs);
}

QString debriefPlainText(const SessionReplay& replay) { return buildDebrief(replay).plainText(); }

}  // namespace heavelab::ui

