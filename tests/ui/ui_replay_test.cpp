// A saved session opened for replay reads as the live run did:
//  * the score table of the replay (its score panel, and the debrief's score breakdown) lists
//    the same rules in the same order with the same text as the live score panel, mid-exercise
//    and at the end — one table of rows (score_rows.h) for all three;
//  * a backtrack to a snapshot is recorded in the session (older files without the field still
//    load), listed by the debrief as "backtrack to t = ... s" with no charts of its own, and a
//    session with snapshots and backtracks re-runs exactly: the session's events with the solver
//    restarted at each snapshot and each backtrack replayed as a restore reproduce every stored
//    float64 of the record bit for bit (a plain run of its scenario does not).
#include <QDir>
#include <QFile>
#include <QHeaderView>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <string>

#include "model/io/scenario.h"
#include "model/physics/signal_table.h"
#include "model/run/simulation.h"
#include "ui/session/console_session.h"
#include "ui/session/session_file.h"
#include "ui/session/session_replay.h"
#include "ui/session/session_rerun.h"
#include "ui/views/console/console_panel.h"
#include "ui/views/console/debrief.h"
#include "ui/views/console/score_panel.h"
#include "ui/views/console/score_rows.h"
#include "ui/views/window/training_station.h"
#include "session_bytes.h"
#include "ui_test_util.h"

using namespace heavelab;
using namespace heavelab::ui;
using namespace heavelab::ui::test;

namespace {

std::filesystem::path fsPath(const QString& p) { return std::filesystem::path(QFile::encodeName(p).toStdString()); }

// EX1 (the actuator fails at 120 s; a reaction is expected within 30 s) cut to 150 s.
Scenario exercise() {
    Scenario s = exerciseById("EX1");
    s.id = "replay-test";
    s.params.set(P::t_end, 150.0);
    return s;
}

// The exercise opened in a fresh window, its run at t = 0.
bool openExercise(MainWindow& w, const QString& dir, const Scenario& ex) {
    const QString path = QDir(dir).filePath(QStringLiteral("exercise.json"));
    saveScenarioFile(ex, fsPath(path));
    const auto before = w.controller().status().runId;
    if (!w.openScenario(path)) return false;
    return waitUntil([&] { return w.controller().status().runId > before && w.controller().params() == ex.params; });
}

// The table's header and rows as text, the cells of a row joined by tabs.
QStringList tableText(const QTableWidget& t) {
    QStringList out;
    QStringList header;
    for (int c = 0; c < t.columnCount(); ++c) header << t.horizontalHeaderItem(c)->text();
    out << header.join(QLatin1Char('\t'));
    for (int r = 0; r < t.rowCount(); ++r) {
        QStringList cells;
        for (int c = 0; c < t.columnCount(); ++c) cells << (t.item(r, c) != nullptr ? t.item(r, c)->text() : QString());
        out << cells.join(QLatin1Char('\t'));
    }
    return out;
}

// The debrief's score breakdown: its header line and the rows after it.
QStringList debriefScoreTable(const QString& text, int rows) {
    const QStringList lines = text.split(QLatin1Char('\n'));
    const qsizetype at = lines.indexOf(QStringLiteral("Score breakdown"));
    if (at < 0 || at + 1 + rows >= lines.size()) return {};
    return lines.mid(at + 1, rows + 1);
}

// Runs to t and waits until the score panel shows the report of that time.
bool scoreAt(MainWindow& w, double t) {
    return runTo(w, t) &&
           waitUntil([&] { return std::abs(w.consolePanel()->scorePanel()->snapshot().t - t) < 1e-9; }, 20000);
}

bool saveSession(MainWindow& w, const QString& path) {
    QSignalSpy saved(&w, &MainWindow::sessionSaveFinished);
    w.saveSession(path);
    return saved.wait(60000) && saved.front().at(0).toBool();
}


bool bitEqual(const std::vector<double>& a, const std::vector<double>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

}  // namespace

class UiReplayTest : public QObject {
    Q_OBJECT
private slots:
    void replayScoreTableReadsAsTheLiveOne();
    void backtrackIsRecordedListedAndRerunsExactly();
    void backtracksOfADiscardedFutureAreDropped();
    void sessionWithoutBacktracksStillLoads();
};

void UiReplayTest::replayScoreTableReadsAsTheLiveOne() {
    QTemporaryDir dir;
    auto w = makeWindow(QSize(1200, 800), false);
    QVERIFY(openExercise(*w, dir.path(), exercise()));
    const QTableWidget& table = *w->consolePanel()->scorePanel()->table();
    // mid-exercise (before the failure: the reaction has nothing to score yet) and at the end
    // (the failure unanswered: the reaction has no value)
    QVERIFY(scoreAt(*w, 75.0));
    const QStringList live75 = tableText(table);
    QVERIFY(scoreAt(*w, 150.0));
    const QStringList live150 = tableText(table);
    QCOMPARE(live150.size(), 7);  // the header, five rules, one reaction
    QCOMPARE(live150.front(), QStringLiteral("Rule\tMeasured\tPoints"));
    QVERIFY2(live150.last().startsWith(QStringLiteral("reaction: actuator failure\t\u2013\t0.0 / 20")), qPrintable(live150.last()));
    QVERIFY2(live150[1].startsWith(QStringLiteral("wob_band\t")) && live150[1].contains(QStringLiteral(" / 40")),
             qPrintable(live150[1]));
    QVERIFY(live75 != live150);

    const QString path = dir.filePath(QStringLiteral("run.hlsession"));
    QVERIFY(saveSession(*w, path));
    QVERIFY(w->openSession(path));
    SessionReplay* r = w->replay();
    QVERIFY(r != nullptr);
    // the title names the session replayed, not the live scenario underneath
    QVERIFY2(w->windowTitle().startsWith(QStringLiteral("HeaveLab \u2014 replay of run.hlsession: EX1")), qPrintable(w->windowTitle()));
    r->seek(75.0);
    QCOMPARE(tableText(table), live75);
    r->seek(150.0);
    QCOMPARE(tableText(table), live150);
    // the debrief prints the same rows
    const QStringList debrief = debriefScoreTable(debriefPlainText(*r), 6);
    QCOMPARE(debrief, live150);
    w->leaveReplay();
    QVERIFY2(!w->windowTitle().contains(QStringLiteral("replay")), qPrintable(w->windowTitle()));
}

void UiReplayTest::backtrackIsRecordedListedAndRerunsExactly() {
    QTemporaryDir dir;
    auto w = makeWindow(QSize(1200, 800), false);
    const Scenario ex = exercise();
    QVERIFY(openExercise(*w, dir.path(), ex));
    SimController& ctl = w->controller();
    // snapshot at 20 s, on to 50 s, back to 20 s; a second snapshot at 35 s, on to 60 s, back
    // to 35 s; then the failure at 120 s and the trainee's answer at ~125 s
    QVERIFY(runTo(*w, 20.0));
    w->takeSnapshot(QStringLiteral("first"));
    QVERIFY(waitUntil([&] { return ctl.snapshots().size() == 1; }));
    QVERIFY(runTo(*w, 50.0));
    const auto run1 = ctl.status().runId;
    w->backtrack(ctl.snapshots()[0].id);
    QVERIFY(waitUntil([&] { return ctl.status().runId > run1 && ctl.status().simTime == 20.0; }));
    QVERIFY(runTo(*w, 35.0));
    w->takeSnapshot(QStringLiteral("second"));
    QVERIFY(waitUntil([&] { return ctl.snapshots().size() == 2; }));
    QVERIFY(runTo(*w, 60.0));
    const auto run2 = ctl.status().runId;
    w->backtrack(ctl.snapshots()[1].id);
    QVERIFY(waitUntil([&] { return ctl.status().runId > run2 && ctl.status().simTime == 35.0; }));
    QVERIFY(runTo(*w, 125.0));
    QVERIFY(!ctl.params().flag(P::active_on));
    // the console has the report of the restored run at 125 s before the trainee acts on it
    QVERIFY(waitUntil([&] { return std::abs(ctl.lastConsole().now.t - 125.0) < 1e-9; }, 20000));
    QVERIFY(waitUntil([&] { return w->consolePanel()->activeButton()->isEnabled(); }));
    w->consolePanel()->activeButton()->click();
    QVERIFY(waitUntil([&] { return ctl.params().flag(P::active_on); }));
    QVERIFY(runTo(*w, 150.0));

    const QString path = dir.filePath(QStringLiteral("backtracked.hlsession"));
    QVERIFY(saveSession(*w, path));
    const SessionData s = loadSessionFile(fsPath(path));
    QCOMPARE(s.rows, 30001L);
    QVERIFY((s.backtracks == std::vector<SessionBacktrack>{{20.0, 50.0}, {35.0, 60.0}}));
    QCOMPARE(s.edits.size(), std::size_t{2});
    QVERIFY(s.edits[0].isSnapshot() && s.edits[1].isSnapshot());
    QCOMPARE(s.edits[0].t, 20.0);
    QCOMPARE(s.edits[1].t, 35.0);
    QCOMPARE(s.actions.size(), std::size_t{1});  // the answer; nothing of the discarded futures
    QVERIFY(s.exactRerun());

    // the re-run with the restarts and restores: every float64 of the record, bit for bit; a
    // plain run of the scenario (no solver restarts) is not
    const std::vector<double> rerun = rerunSessionRecord(s);
    QVERIFY2(bitEqual(rerun, s.samples), "the re-run of the session differs from its record");
    struct Rows : SampleSink {
        std::vector<double> v;
        void onSample(const Sample& smp) override {
            for (const SignalSpec& sp : signalTable()) v.push_back(sp.read(smp));
        }
    } plain;
    runToEnd(s.scenario.params, s.scenario.events, plain);
    QVERIFY(!bitEqual(plain.v, s.samples));

    // the debrief: each named as what it was, no charts of their own, the re-run exact
    QVERIFY(w->openSession(path));
    const QString text = debriefPlainText(*w->replay());
    QVERIFY2(text.contains(QStringLiteral("20.000\tinstructor\tbacktrack to t = 20.00 s\tfrom t = 50.00 s")), qPrintable(text));
    QVERIFY(text.contains(QStringLiteral("35.000\tinstructor\tbacktrack to t = 35.00 s\tfrom t = 60.00 s")));
    QVERIFY(text.contains(QStringLiteral("20.000\tinstructor\tsnapshot taken")));
    QVERIFY(!text.contains(QStringLiteral("parameter edit")));
    QVERIFY(!text.contains(QStringLiteral("close, not exact")));
    QVERIFY(text.contains(QStringLiteral("Re-run\texact (its events re-run with the solver restarted at its 2 snapshot(s) and 2 backtrack(s)")));
    QVERIFY(text.contains(QStringLiteral(": actuator failure")));  // the failure has its charts
    QVERIFY(!text.contains(QStringLiteral(": backtrack")));
    QVERIFY(!text.contains(QStringLiteral(": snapshot")));
    w->leaveReplay();
}

void UiReplayTest::backtracksOfADiscardedFutureAreDropped() {
    ConsoleSession c;
    c.noteBacktrack(40.0, 100.0);
    c.noteBacktrack(80.0, 90.0);   // the run went on from 40 s, took a snapshot at 80 s, went back
    c.noteBacktrack(40.0, 110.0);  // back before 80 s: that backtrack was in the future given up
    QVERIFY((c.backtracks() == std::vector<SessionBacktrack>{{40.0, 100.0}, {40.0, 110.0}}));
    c.clearLog();  // a restart at t = 0
    QVERIFY(c.backtracks().empty());
}

void UiReplayTest::sessionWithoutBacktracksStillLoads() {
    SessionData d;
    d.scenario = exercise();
    d.scenario.params.set(P::t_end, 1.0);
    d.scenario.events.clear();
    d.scenario.scoring.reset();  // its reaction names an event this session has not
    d.dt = d.scenario.params[P::dt_out];
    d.edits = {{0.5, {std::string(kSessionEditSnapshot)}}};
    d.backtracks = {{0.5, 0.8}};
    d.rows = 201;
    d.samples = rerunSessionRecord(d);
    QCOMPARE(d.samples.size(), std::size_t{201} * kSignalCount);
    const std::string bytes = sessionToBytes(d);
    const SessionData back = sessionFromBytes(bytes, "s.hlsession");
    QVERIFY(back.backtracks == d.backtracks);
    QVERIFY(back.exactRerun());
    QVERIFY(bitEqual(rerunSessionRecord(back), d.samples));

    // the same file as written before backtracks were recorded: no "backtracks" in its header
    nlohmann::json h = sessionHeaderOf(bytes);
    QVERIFY(h.contains("backtracks"));
    h.erase("backtracks");
    const SessionData older = sessionFromBytes(sessionWithHeader(bytes, h), "old.hlsession");
    QVERIFY(older.backtracks.empty());
    QVERIFY(older.edits == d.edits);
    QVERIFY(bitEqual(older.samples, d.samples));

    // a backtrack to a time later than the one it was made from is refused, naming it
    h["backtracks"] = nlohmann::json::array({{{"t", 0.9}, {"from", 0.8}}});
    std::string message;
    try {
        sessionFromBytes(sessionWithHeader(bytes, h), "bad.hlsession");
    } catch (const std::invalid_argument& e) {
        message = e.what();
    }
    QVERIFY2(message.rfind("bad.hlsession: backtrack to t = 0.9 s from 0.8 s", 0) == 0, message.c_str());
}

QTEST_MAIN(UiReplayTest)
#include "ui_replay_test.moc"
