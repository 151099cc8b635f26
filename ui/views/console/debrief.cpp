#include "ui/views/console/debrief.h"


#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>

#include "model/physics/signal_table.h"
#include "ui/session/session_replay.h"
#include "ui/views/console/debrief_bounds.h"
#include "ui/views/console/score_rows.h"
#include "ui/views/kpi_catalog.h"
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

// A backtrack as what it was: the run went back to a snapshot; it changes nothing to look at
// (the record after it is the run continued from the snapshot).
TimelineRow backtrackRow(const SessionBacktrack& b) {
    return {b.t, QStringLiteral("instructor"), QStringLiteral("backtrack to t = %1 s").arg(num(b.t, 2)),
            QStringLiteral("from t = %1 s").arg(num(b.from, 2)), false};
}

// Whether a re-run from the session reproduces its record, and why.
QString rerunVerdict(const SessionData& d) {
    if (!d.exactRerun()) {
        const std::size_t n = d.edits.size() - d.snapshotCount();
        return QStringLiteral("close, not exact: %1 change(s) were applied between samples (live edits, re-scheduled "
                              "timelines, faults triggered now)")
            .arg(n);
    }
    if (d.edits.empty() && d.backtracks.empty())
        return QStringLiteral("exact (heavelab-cli run of the session's scenario reproduces the record bit for bit)");
    const QString restores = d.backtracks.empty()
                                 ? QString()
                                 : QStringLiteral(" and %1 backtrack(s) to them as restores of the state taken there").arg(d.backtracks.size());
    return QStringLiteral("exact (its events re-run with the solver restarted at its %1 snapshot(s)%2 reproduce the "
                          "record bit for bit)")
        .arg(d.snapshotCount())
        .arg(restores);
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

// "key = value unit" at the report's precision (4 significant digits), switches and choices by name
QString setText(const ScenarioEvent& e) {
    QStringList parts;
    for (const auto& [id, v] : e.set) {
        const ParamSpec& spec = paramSpec(id);
        const QString key = QString::fromUtf8(spec.key.data(), static_cast<int>(spec.key.size()));
        const QString unit = QString::fromUtf8(spec.unit.data(), static_cast<int>(spec.unit.size()));
        QString value;
        if (spec.kind == ParamKind::kBool) {
            value = v != 0.0 ? QStringLiteral("true") : QStringLiteral("false");
        } else if (spec.kind == ParamKind::kChoice) {
            const auto choices = paramChoices(id);
            const auto i = static_cast<std::size_t>(v);
            value = i < choices.size() ? QString::fromUtf8(choices[i].data(), static_cast<int>(choices[i].size())) : significantText(v, 4);
        } else {
            value = significantText(v, 4) + (unit == QStringLiteral("-") ? QString() : QStringLiteral(" ") + unit);
        }
        parts << QStringLiteral("%1 = %2").arg(key, value);
    }
    return parts.join(QStringLiteral(", "));
}

ReportDocument buildDebrief(const SessionReplay& r) {
    const SessionData& d = r.data();
    const Scenario& sc = d.scenario;
    const QString title = debriefLabel(QString::fromStdString(sc.title.empty() ? sc.id : sc.title));
    ReportDocument doc(QStringLiteral("HeaveLab debrief"));
    doc.setHeader(QStringLiteral("HeaveLab debrief \u2014 %1").arg(title), QString());
    doc.setFooter(QStringLiteral("session %1").arg(QString::fromStdString(sc.id)));
    doc.addHeading(QStringLiteral("Debrief: %1").arg(title), 0);
    if (!sc.description.empty())
        doc.addParagraph(debriefLabel(QString::fromStdString(sc.description), kMaxDebriefDescriptionChars));
    const auto person = [](const std::string& s) { return s.empty() ? QStringLiteral("not recorded") : QString::fromStdString(s); };
    doc.addKeyValueTable({{QStringLiteral("Scenario"), QString::fromStdString(sc.id)},
                          {QStringLiteral("Trainee"), person(d.trainee)},
                          {QStringLiteral("Instructor"), person(d.instructor)},
                          {QStringLiteral("Length"), QStringLiteral("%1 s (%2 samples, dt %3 s)").arg(num(r.duration(), 1)).arg(d.rows).arg(d.dt)},
                          {QStringLiteral("Events"), QString::number(sc.events.size())},
                          {QStringLiteral("Trainee actions"),
                           QString::number(std::count(d.eventSources.begin(), d.eventSources.end(), std::string("trainee")))},
                          {QStringLiteral("Re-run"), rerunVerdict(d)}});

    // score: the scorer over the whole record (the replay's last console report)
    doc.addHeading(QStringLiteral("Score"), 1);
    const auto& tl = r.consoleTimeline();
    const ScoreSnapshot sc0 = tl.empty() ? ScoreSnapshot{} : tl.back().score;
    if (sc0.valid) {
        doc.addParagraph(QStringLiteral("Score: %1 / 100").arg(num(sc0.score, 1)));
        // the score panel's own rows: the debrief reads as the console did
        std::vector<QStringList> rows;
        for (const ScoreRowText& l : scoreRowTexts(sc0)) rows.push_back({l.rule, l.measured, l.points});
        doc.addTable(scoreRowHeader(), std::move(rows), QStringLiteral("Score breakdown"), {false, true, true});
    } else {
        doc.addParagraph(QStringLiteral("This session has no score (no scoring rules)."));
    }

    // the event timeline
    std::vector<TimelineRow> rows;
    for (std::size_t i = 0; i < sc.events.size(); ++i)
        rows.push_back({sc.events[i].t, QString::fromStdString(d.eventSources[i]),
                        debriefLabel(QString::fromStdString(sc.events[i].label)), debriefLabel(setText(sc.events[i]))});
    for (const SessionEdit& e : d.edits) {
        TimelineRow row = editRow(e);
        row.detail = debriefLabel(row.detail);
        rows.push_back(row);
    }
    for (const SessionBacktrack& b : d.backtracks) rows.push_back(backtrackRow(b));
    std::stable_sort(rows.begin(), rows.end(), [](const TimelineRow& a, const TimelineRow& b) { return a.t < b.t; });
    doc.addHeading(QStringLiteral("Event timeline"), 1);
    if (rows.empty()) {
        doc.addParagraph(QStringLiteral("No events, actions or edits in this session."));
    } else {
        std::vector<QStringList> table;
        for (const TimelineRow& row : rows) {
            if (table.size() == kMaxDebriefTableRows) break;
            table.push_back({num(row.t, 3), row.source, row.what, row.detail});
        }
        if (rows.size() > kMaxDebriefTableRows)
            doc.addParagraph(QStringLiteral("The table lists the first %1 of %2 entries (the session file holds them all).")
                                 .arg(kMaxDebriefTableRows)
                                 .arg(rows.size()));
        doc.addTable({QStringLiteral("t [s]"), QStringLiteral("Source"), QStringLiteral("Event"), QStringLiteral("Set")},
                     std::move(table), QStringLiteral("Events of the run, the trainee's actions and live edits"), {true, false, false, false});
    }

    // charts around each event
    ReportChartOptions opt;
    opt.markEdits = true;
    opt.columns = 900;
    const RunStore& store = r.store();
    // only what changed the run gets charts (a snapshot, a backtrack or a re-scheduled timeline
    // does not)
    std::vector<TimelineRow> charted;
    for (const TimelineRow& row : rows)
        if (row.charts) charted.push_back(row);
    std::vector<double> times;
    for (const TimelineRow& row : charted) times.push_back(row.t);
    const std::vector<DebriefGroup> groups = groupDebriefEvents(times, kDebriefWindow, r.duration());
    if (!groups.empty() && groups.back().last + 1 < charted.size())
        doc.addParagraph(QStringLiteral("Charts follow for the first %1 groups of events close in time (up to %2 s "
                                        "apart), through t = %3 s; the %4 later entries are in the table and the "
                                        "session file only.")
                             .arg(groups.size())
                             .arg(num(2 * kDebriefWindow, 0), num(charted[groups.back().last].t, 1))
                             .arg(charted.size() - groups.back().last - 1));
    for (const DebriefGroup& g : groups) {
        const TimelineRow& row = charted[g.first];
        const std::size_t n = g.last - g.first + 1;
        const QString what = n == 1 ? row.what : QStringLiteral("%1 and %2 more").arg(row.what).arg(n - 1);
        const QString when = n == 1 ? num(row.t, 2) : QStringLiteral("%1\u2013%2").arg(num(row.t, 2), num(charted[g.last].t, 2));
        doc.addHeading(QStringLiteral("t = %1 s: %2").arg(when, what), 2);
        doc.addChart(debriefLoadChart(store, g.t0, g.t1, opt),
                     QStringLiteral("Bit load and hook load around \u201c%1\u201d").arg(what), 55);
        doc.addChart(timeChartOfStore(store, {Sig::stroke, Sig::rope_load}, g.t0, g.t1, opt),
                     QStringLiteral("Stroke and rope load around \u201c%1\u201d").arg(what), 55);
    }
    if (charted.empty() && r.duration() > 0) {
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

