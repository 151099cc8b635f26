// The driller's console, live score, session record/replay:
//  * the console shows the model's instruments (RigInstruments on a headless run of the same
//    scenario, to the same sample) — bit for bit;
//  * the live score at the stop time equals `heavelab-cli run --scenario X --score` of the saved
//    session's scenario, where the trainee's console actions are events — the same JSON text;
//  * the saved session's record re-runs exactly: the model run of its scenario (with the actions
//    as events) reproduces every stored float64 sample bit for bit;
//  * save -> open: the replayed samples equal the originals bit for bit (float64 in the file, the
//    live float32 record on the charts), the replay console equals the live one at the end;
//  * damaged session files are refused with one line naming what is wrong;
//  * a session carries its trainee and instructor (a session without them still loads), the
//    debrief prints them, Compare sessions puts two sessions of one exercise side by side and
//    refuses two of different exercises;
//  * an exercise pauses at its t_end with the score final, in the window and with
//    `heavelab --scenario X --run-for T --quit`; a plain scenario runs on past its t_end;
//  * the console window at 1024x700: every control and gauge inside the window, none overlapping,
//    no button text clipped.
#include <QComboBox>
#include <QDialog>
#include <QDir>
#include <QFile>
#include <QLabel>
#include <QProcess>
#include <QPushButton>
#include <QSignalSpy>
#include <QStatusBar>
#include <QTableWidget>
#include <QRegularExpression>
#include <QScreen>
#include <QTemporaryDir>
#include <QTimer>
#include <QTest>

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>
#include <fstream>
#include <string>

#include "model/training/rig_instruments.h"
#include "model/io/scenario.h"
#include "model/training/scoring.h"
#include "model/physics/signal_table.h"
#include "model/run/simulation.h"
#include "ui/session/alarm_latch.h"
#include "ui/session/console_feed.h"
#include "ui/session/session_compare.h"
#include "ui/session/session_file.h"
#include "ui/views/report/run_report.h"
#include "ui/session/session_replay.h"
#include "ui/views/console/alarm_lamp.h"
#include "ui/views/console/bar_gauge.h"
#include "ui/views/console/console_panel.h"
#include "ui/views/console/debrief.h"
#include "ui/views/console/score_panel.h"
#include "ui/views/kpi_panel.h"
#include "ui/views/plot_panel.h"
#include "ui/views/trace_catalog.h"
#include "ui/views/window/screen_fit.h"
#include "ui/views/window/training_station.h"
#include "session_bytes.h"
#include "ui_test_util.h"

using namespace heavelab;
using namespace heavelab::ui;
using namespace heavelab::ui::test;

namespace {

std::filesystem::path fsPath(const QString& p) { return std::filesystem::path(QFile::encodeName(p).toStdString()); }

void writeFile(const QString& path, const std::string& bytes) {
    std::ofstream f(fsPath(path), std::ios::binary);
    f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

// The exercise used below: EX1 (very hard rock, A3's compensator; the actuator fails at 120 s)
// cut to 150 s.
Scenario exercise() {
    Scenario s = exerciseById("EX1");
    s.id = "console-test";
    s.params.set(P::t_end, 150.0);
    return s;
}

struct Rows : SampleSink {
    std::vector<double> v;
    std::vector<Sample> samples;
    void onSample(const Sample& s) override {
        for (const SignalSpec& sp : signalTable()) v.push_back(sp.read(s));
        samples.push_back(s);
    }
};

// The first chart's first line as drawn ends at t (s), within one decimation bucket.
bool chartsEndAt(MainWindow& w, double t) {
    const QList<QPointF> pts = w.plotPanel()->seriesPoints(0, 0);
    return !pts.isEmpty() && std::abs(pts.back().x() - t) <= 0.1;
}

// A label of the status bar reads exactly text.
bool statusShows(MainWindow& w, const QString& text) {
    for (const QLabel* l : w.statusBar()->findChildren<QLabel*>())
        if (l->text() == text) return true;
    return false;
}

bool waitConsoleAt(MainWindow& w, double t) {
    return waitUntil([&] { return std::abs(w.controller().lastConsole().now.t - t) < 1e-9; }, 20000);
}

}  // namespace

class UiConsoleTest : public QObject {
    Q_OBJECT
private slots:
    void alarmLatchSequence();
    void sessionFileRoundTripAndRefusals();
    void sessionCarriesWhoAndComparesSideBySide();
    void consoleShowsTheModelsInstruments();
    void liveScoreSessionReplayAndRerun();
    void consoleLayoutAt1024x700();
    void consoleLayoutAt1024x700_data();
    void exerciseEndsAtItsEndTime();
    void reportRerunsAnExerciseFromItsStart();
    void scoreTableShowsADashForARuleWithoutData();
    void briefingDialogHoldsTheRunUntilItCloses();
    void kpiHeadingsNameTheLoadedExercise();
    void consoleWindowFitsTheWorkArea();
};

void UiConsoleTest::alarmLatchSequence() {
    AlarmLatch l;
    l.update(0, kAlarmRopeOverload);  // a spike between two refreshes, gone again
    QCOMPARE(l.state(2), LampState::kUnacknowledged);
    QCOMPARE(l.count(2), 1);
    l.update(0, 0);
    QCOMPARE(l.state(2), LampState::kUnacknowledged);  // latched until acknowledged
    l.acknowledge();
    QCOMPARE(l.state(2), LampState::kOff);
    l.update(kAlarmStrokeLimit, kAlarmStrokeLimit);
    l.acknowledge();
    QCOMPARE(l.state(0), LampState::kAcknowledged);  // steady while active
    l.update(kAlarmStrokeLimit, kAlarmStrokeLimit);
    QCOMPARE(l.count(0), 1);  // still the same occurrence
    l.update(0, 0);
    QCOMPARE(l.state(0), LampState::kOff);
    QVERIFY(!l.anyUnacknowledged());
}

void UiConsoleTest::sessionFileRoundTripAndRefusals() {
    SessionData d;
    d.scenario = exercise();
    d.scenario.params.set(P::t_end, 2.0);
    d.scenario.events = {{1.0, {{P::active_on, 0.0}}, "trainee: active compensation off", EventSource::kTrainee}};
    d.eventSources = {"trainee"};
    d.actions = {{1.0, "active_on", 0.0, "trainee: active compensation off"}};
    d.edits = {{0.5, {"k6"}}};
    d.dt = d.scenario.params[P::dt_out];
    Rows r;
    runToEnd(d.scenario.params, d.scenario.events, r);
    d.rows = static_cast<long>(r.samples.size());
    QCOMPARE(d.rows, 401L);
    d.samples = r.v;
    d.scoreJson = R"({"score":50.0,"rules":[]})";

    const std::string bytes = sessionToBytes(d);
    const SessionData back = sessionFromBytes(bytes, "s.hlsession");
    QCOMPARE(back.rows, d.rows);
    QVERIFY(std::memcmp(back.samples.data(), d.samples.data(), d.samples.size() * sizeof(double)) == 0);
    QVERIFY(back.scenario.events == d.scenario.events);
    QVERIFY(back.scenario.params == d.scenario.params);
    QVERIFY(back.actions == d.actions);
    QVERIFY(back.edits == d.edits);
    QVERIFY(!back.exactRerun());
    QCOMPARE(back.eventSources, d.eventSources);
    QCOMPARE(sessionToBytes(back), bytes);  // deterministic

    auto refusal = [](const std::string& b) {
        try {
            sessionFromBytes(b, "s.hlsession");
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string("(accepted)");
    };
    const auto contains = [](const std::string& s, const char* what) { return s.find(what) != std::string::npos; };
    // truncated anywhere: in the preamble, the header, the record, the checksum
    for (std::size_t cut : {std::size_t{10}, std::size_t{40}, bytes.size() / 2, bytes.size() - 9, bytes.size() - 1}) {
        const std::string m = refusal(bytes.substr(0, cut));
        QVERIFY2(contains(m, "truncated") || contains(m, "header is not valid JSON"), m.c_str());
        QVERIFY2(m.find('\n') == std::string::npos, m.c_str());
        QVERIFY2(m.rfind("s.hlsession: ", 0) == 0, m.c_str());
    }
    QVERIFY(contains(refusal(bytes.substr(0, bytes.size() - 1)), "truncated: the record of 401 rows needs"));
    QVERIFY(contains(refusal("HEAVELAB-SESSIOX" + bytes.substr(16)), "not a HeaveLab session file"));
    std::string v9 = bytes;
    v9[16] = 9;
    QVERIFY(contains(refusal(v9), "session format version 9 is not supported"));
    std::string damaged = bytes;
    damaged[bytes.size() - 100] ^= 0x01;
    QVERIFY(contains(refusal(damaged), "checksum mismatch"));
    QVERIFY(contains(refusal(bytes + "x"), "1 bytes of unexpected data after the record"));

    // through the window: refused with one line, nothing replayed
    QTemporaryDir dir;
    const QString cut = dir.filePath(QStringLiteral("cut.hlsession"));
    writeFile(cut, bytes.substr(0, bytes.size() / 2));
    auto w = makeWindow(QSize(1200, 800), false);
    QVERIFY(!w->openSession(cut));
    QVERIFY2(w->lastError().contains(QStringLiteral("cut.hlsession: truncated")), qPrintable(w->lastError()));
    QVERIFY(!w->lastError().contains(QLatin1Char('\n')));
    QVERIFY(w->replay() == nullptr);
}

// The header's JSON replaced by edit(header) (session_bytes.h).
std::string withHeader(const std::string& bytes, const std::function<void(nlohmann::json&)>& edit) {
    nlohmann::json h = sessionHeaderOf(bytes);
    edit(h);
    return sessionWithHeader(bytes, h);
}

void UiConsoleTest::sessionCarriesWhoAndComparesSideBySide() {
    // A: the trainee slacks off at 1.0 s; B: at 1.5 s and again at 1.8 s
    SessionData a;
    a.scenario = exercise();
    a.scenario.params.set(P::t_end, 2.0);
    a.dt = a.scenario.params[P::dt_out];
    a.scoreJson = R"({"score": 61.5, "rules": [{"name": "wob_band", "value": 0.5, "unit": "-", "points": 20.0, "max_points": 40},
        {"name": "reaction: actuator failure", "value": 4.25, "unit": "s", "points": 17.2, "max_points": 20}]})";
    a.edits = {{0.5, {std::string(kSessionEditSnapshot)}}, {0.8, {"k6"}}};
    a.trainee = "T. Rainee 042";
    a.instructor = "I. Structor";
    SessionData b = a;
    const ScenarioEvent slack{1.0, {{P::y_ref_offset, 0.001}}, "slack off", EventSource::kTrainee};
    a.scenario.events = {slack};
    b.scenario.events = {slack, slack};
    b.scenario.events[0].t = 1.5;
    b.scenario.events[1].t = 1.8;
    b.scoreJson = R"({"score": 40.0, "rules": [{"name": "wob_band", "value": 0.3, "unit": "-", "points": 12.0, "max_points": 40},
        {"name": "reaction: actuator failure", "value": null, "unit": "s", "points": 0, "max_points": 20}]})";
    b.trainee = "Second Trainee";
    b.instructor.clear();
    b.edits.clear();
    for (SessionData* s : {&a, &b}) {
        s->eventSources.assign(s->scenario.events.size(), "trainee");
        Rows r;
        runToEnd(s->scenario.params, s->scenario.events, r);
        s->rows = static_cast<long>(r.samples.size());
        s->samples = r.v;
    }

    // the names go through the file
    const std::string bytes = sessionToBytes(a);
    const SessionData back = sessionFromBytes(bytes, "a.hlsession");
    QCOMPARE(back.trainee, a.trainee);
    QCOMPARE(back.instructor, a.instructor);
    // a session recorded without them loads, with them empty
    const SessionData old = sessionFromBytes(
        withHeader(bytes, [](nlohmann::json& h) { h.erase("trainee");
            h.erase("instructor"); }), "old.hlsession");
    QVERIFY(old.trainee.empty() && old.instructor.empty());
    QCOMPARE(old.rows, a.rows);
    try {
        sessionFromBytes(withHeader(bytes, [](nlohmann::json& h) { h["trainee"] = 42; }), "bad.hlsession");
        QFAIL("a numeric trainee was accepted");
    } catch (const std::invalid_argument& e) {
        QCOMPARE(std::string(e.what()), std::string("bad.hlsession: header field \"trainee\" must be a string"));
    }

    // side by side: rules (points), events matched by label and occurrence, reaction times
    const SessionComparison c = compareSessions(a, b);
    QCOMPARE(c.scoreA.value(), 61.5);
    QCOMPARE(c.scoreB.value(), 40.0);
    QCOMPARE(c.rules.size(), std::size_t{1});
    QCOMPARE(c.rules[0].name, std::string("wob_band"));
    QCOMPARE(c.rules[0].a.value(), 20.0);
    QCOMPARE(c.rules[0].b.value(), 12.0);
    QCOMPARE(c.events.size(), std::size_t{2});
    QCOMPARE(c.events[0].name, std::string("slack off"));
    QCOMPARE(c.events[0].a.value(), 1.0);
    QCOMPARE(c.events[0].b.value(), 1.5);
    QCOMPARE(c.events[1].name, std::string("slack off (2)"));
    QVERIFY(!c.events[1].a.has_value());
    QCOMPARE(c.events[1].b.value(), 1.8);
    QCOMPARE(c.reactions.size(), std::size_t{1});
    QCOMPARE(c.reactions[0].name, std::string("actuator failure"));
    QCOMPARE(c.reactions[0].a.value(), 4.25);
    QVERIFY(!c.reactions[0].b.has_value());  // never answered
    SessionData other = b;
    other.scenario.id = "EX2";
    try {
        compareSessions(a, other);
        QFAIL("sessions of different exercises were compared");
    } catch (const std::invalid_argument& e) {
        QVERIFY2(std::string(e.what()).find("different exercises (\"console-test\" and \"EX2\")") != std::string::npos, e.what());
    }

    // through the window: File -> Compare sessions' dialog, and its refusal in one line
    QTemporaryDir dir;
    const QString pa = dir.filePath(QStringLiteral("a.hlsession")), pb = dir.filePath(QStringLiteral("b.hlsession")),
                  po = dir.filePath(QStringLiteral("other.hlsession"));
    saveSessionFile(a, fsPath(pa));
    saveSessionFile(b, fsPath(pb));
    saveSessionFile(other, fsPath(po));
    auto w = makeWindow(QSize(1200, 800), true);  // interactive, but offscreen: loading an exercise asks nobody
    QVERIFY(w->loadExercise(QStringLiteral("EX1")));
    QVERIFY(w->training()->sessionPeople().trainee.empty());
    QVERIFY(w->training()->compareSessions(pa, pb));
    auto* dlg = w->findChild<QDialog*>(QStringLiteral("compareSessionsDialog"));
    QVERIFY(dlg != nullptr && dlg->isVisible());
    auto* score = dlg->findChild<QTableWidget*>(QStringLiteral("compareScore"));
    auto* events = dlg->findChild<QTableWidget*>(QStringLiteral("compareEvents"));
    auto* reactions = dlg->findChild<QTableWidget*>(QStringLiteral("compareReactions"));
    QVERIFY(score && events && reactions);
    QCOMPARE(score->rowCount(), 2);
    QCOMPARE(score->item(0, 1)->text(), QStringLiteral("61.5"));
    QCOMPARE(score->item(0, 2)->text(), QStringLiteral("40.0"));
    QCOMPARE(score->item(1, 0)->text(), QStringLiteral("wob_band"));
    QCOMPARE(events->item(1, 1)->text(), QStringLiteral("\u2014"));
    QCOMPARE(events->item(1, 2)->text(), QStringLiteral("1.80"));
    QCOMPARE(reactions->item(0, 1)->text(), QStringLiteral("4.25"));
    bool named = false;
    for (const QLabel* l : dlg->findChildren<QLabel*>())
        named = named || (l->text().contains(QStringLiteral("T. Rainee 042, instructor I. Structor")) &&
                          l->text().contains(QStringLiteral("Second Trainee")));
    QVERIFY(named);
    dlg->close();
    QVERIFY(!w->training()->compareSessions(pa, po));
    QVERIFY2(w->lastError().contains(QStringLiteral("different exercises")), qPrintable(w->lastError()));
    QVERIFY(!w->lastError().contains(QLatin1Char('\n')));

    // the debrief of a replayed session names them
    QVERIFY(w->openSession(pa));
    // the console's briefing is the replayed session's: it ends at 2 s, replayed to its end
    const QString brief = w->consolePanel()->briefingLabel()->text();
    QVERIFY2(brief.contains(QStringLiteral("Time left:</b> 0 s")), qPrintable(brief));
    const QString text = debriefPlainText(*w->replay());
    if (!text.isEmpty()) {
        QVERIFY2(text.contains(QStringLiteral("T. Rainee 042")), qPrintable(text.left(400)));
        QVERIFY(text.contains(QStringLiteral("I. Structor")));
        // a snapshot is listed as what it is and gets no charts of its own; an edit does
        QVERIFY(text.contains(QStringLiteral("snapshot taken")));
        QVERIFY(!text.contains(QStringLiteral("(snapshot)")));
        QVERIFY(!text.contains(QStringLiteral("t = 0.50 s: snapshot taken")));
        // the edit's chart group (events close in time share one) starts at it
        QVERIFY2(text.contains(QRegularExpression(QStringLiteral("t = 0\\.80[^:\\n]*: parameter edit"))), qPrintable(text.left(1200)));
    }
    // bit load and hook load on their own axes, each fitted to its own data
    const TimeChartSpec load = debriefLoadChart(w->replay()->store(), 0.0, 2.0);
    QCOMPARE(static_cast<int>(load.lines.size()), 2);
    QCOMPARE(load.lines[0].axis, 0);
    QCOMPARE(load.lines[1].axis, 1);
    QVERIFY2(load.yTitle[0].startsWith(traceInfo(Sig::bit_load).label), qPrintable(load.yTitle[0]));
    QVERIFY2(load.yTitle[1].startsWith(traceInfo(Sig::hook_load).label), qPrintable(load.yTitle[1]));
    for (int axis = 0; axis < 2; ++axis) {
        double lo = 1e300, hi = -1e300;
        for (const QPointF& p : load.points[static_cast<std::size_t>(axis)]) lo = std::min(lo, p.y()), hi = std::max(hi, p.y());
        // the axis spans its own signal: no more than a few times the signal's own swing
        QVERIFY(load.y[axis].lo <= lo && load.y[axis].hi >= hi);
        QVERIFY2(load.y[axis].hi - load.y[axis].lo < 4.0 * (hi - lo) + 1.0,
                 qPrintable(QStringLiteral("axis %1: [%2, %3] for data [%4, %5]").arg(axis).arg(load.y[axis].lo).arg(load.y[axis].hi).arg(lo).arg(hi)));
    }
    // back to live: the loaded exercise's briefing again (EX1, 300 s)
    w->leaveReplay();
    QVERIFY2(w->consolePanel()->briefingLabel()->text().contains(QStringLiteral("Time left:</b> 300 s")),
             qPrintable(w->consolePanel()->briefingLabel()->text()));
}

void UiConsoleTest::consoleShowsTheModelsInstruments() {
    auto w = makeWindow(QSize(1200, 800), false);
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 25.0));
    QVERIFY(waitConsoleAt(*w, 25.0));
    const ConsoleReport live = w->controller().lastConsole();

    // independently: the model's instruments over a headless run of the same preset
    const Params p = presetById("A3").params;
    Simulation sim(p);
    RigInstruments inst(p, buildModelConstants(p));
    struct Feed : SampleSink {
        RigInstruments& i;
        InstrumentReading last;
        explicit Feed(RigInstruments& r) : i(r) {}
        void onSample(const Sample& s) override { last = i.update(s); }
    } feed(inst);
    sim.advanceTo(25.0, feed);
    const InstrumentReading& m = feed.last;
    QCOMPARE(live.now.t, m.t);
    QCOMPARE(live.now.hookLoad, m.hookLoad);
    QCOMPARE(live.now.wobIndicator, m.wobIndicator);
    QCOMPARE(live.now.bitLoad, m.bitLoad);
    QCOMPARE(live.now.stroke, m.stroke);
    QCOMPARE(live.now.ropeLoad, m.ropeLoad);
    QVERIFY(std::isnan(live.now.stringSensor));  // A3 has no sub: no string load sensor
    QCOMPARE(live.setup.wobSetpoint, m.wobSetpoint);
    QCOMPARE(live.setup.strokeAlarm, m.strokeLimit);
    // the paper's point, visible: the WOB indicator (hook-load based) is not the bit load
    QVERIFY(std::abs(live.now.wobIndicator - live.now.bitLoad) > 1.0);

    // and the console widgets show these numbers (kN)
    ConsolePanel* c = w->consolePanel();
    QCOMPARE(c->hookGauge()->value(), m.hookLoad * 1e-3);
    QCOMPARE(c->wobGauge()->value(), m.wobIndicator * 1e-3);
    QCOMPARE(c->bitGauge()->value(), m.bitLoad * 1e-3);
    QCOMPARE(c->strokeGauge()->value(), m.stroke);
    QCOMPARE(c->sensorGauge()->valueText(), QStringLiteral("no sub"));
    QCOMPARE(c->setpointLabel()->text(), QStringLiteral("%1 kN").arg(m.wobSetpoint * 1e-3, 0, 'f', 1));
}

void UiConsoleTest::liveScoreSessionReplayAndRerun() {
    QTemporaryDir dir;
    const Scenario ex = exercise();
    const QString exPath = dir.filePath(QStringLiteral("exercise.json"));
    saveScenarioFile(ex, fsPath(exPath));
    auto w = makeWindow(QSize(1200, 800), false);
    const auto before = w->controller().status().runId;
    QVERIFY(w->openScenario(exPath));
    QVERIFY(waitUntil([&] { return w->controller().status().runId > before && w->controller().params() == ex.params; }));

    // the trainee: slack off 5 kN at ~30 s, pick up 5 kN at ~60 s; the actuator fails at 120 s
    // (the exercise's event); compensation back on at ~125 s
    ConsolePanel* c = w->consolePanel();
    QVERIFY(runTo(*w, 30.0));
    QVERIFY(waitConsoleAt(*w, 30.0));
    QVERIFY(c->slackOffButton()->isEnabled());
    const double sp0 = w->controller().lastConsole().setup.wobSetpoint;
    c->slackOffButton()->click();  // step 5 kN (the default)
    QVERIFY(waitUntil([&] { return std::abs(w->controller().lastConsole().setup.wobSetpoint - (sp0 + 5e3)) < 1e-6; }));
    QVERIFY(runTo(*w, 60.0));
    QVERIFY(waitConsoleAt(*w, 60.0));
    c->pickUpButton()->click();
    QVERIFY(waitUntil([&] { return std::abs(w->controller().lastConsole().setup.wobSetpoint - sp0) < 1e-6; }));
    QVERIFY(runTo(*w, 125.0));
    QVERIFY(waitConsoleAt(*w, 125.0));
    QVERIFY(!w->controller().params().flag(P::active_on));  // the failure happened
    QVERIFY(!c->activeButton()->isChecked());
    c->activeButton()->click();
    QVERIFY(waitUntil([&] { return w->controller().params().flag(P::active_on); }));
    QVERIFY(runTo(*w, 150.0));  // the scenario's t_end
    QVERIFY(waitConsoleAt(*w, 150.0));
    const ConsoleReport end = w->controller().lastConsole();
    QVERIFY(end.score.valid);
    QVERIFY(end.score.final);
    QVERIFY(end.score.score > 0 && end.score.score <= 100);
    QCOMPARE(c->scorePanel()->scoreText(), QString::number(end.score.score, 'f', 1));
    QVERIFY(c->scorePanel()->table()->rowCount() == static_cast<int>(end.score.rules.size()));
    // the reaction rule counted the trainee's answer (EX1: within 30 s of the failure)
    bool reacted = false;
    for (const ScoreLine& l : end.score.rules)
        if (l.name.startsWith(QStringLiteral("reaction")) && l.points > 0 && l.value > 5.0 && l.value < 5.1) reacted = true;
    QVERIFY(reacted);

    // save the session
    const QString sessionPath = dir.filePath(QStringLiteral("run.hlsession"));
    QSignalSpy saved(w.get(), &MainWindow::sessionSaveFinished);
    w->training()->setSessionPeople({"Trainee 7", "Instructor 3"});
    w->saveSession(sessionPath);
    QVERIFY(saved.wait(30000));
    QVERIFY2(saved.front().at(0).toBool(), qPrintable(saved.front().at(1).toString()));
    const SessionData s = loadSessionFile(fsPath(sessionPath));
    QCOMPARE(s.rows, 30001L);
    QCOMPARE(s.trainee, std::string("Trainee 7"));
    QCOMPARE(s.instructor, std::string("Instructor 3"));
    QVERIFY(s.exactRerun());
    QCOMPARE(static_cast<int>(s.scenario.events.size()), 4);  // 3 trainee actions + the failure
    QCOMPARE(static_cast<int>(s.actions.size()), 3);
    QCOMPARE(s.eventSources, (std::vector<std::string>{"trainee", "trainee", "scenario", "trainee"}));
    QCOMPARE(s.scenario.events[2].label, std::string("actuator failure"));
    QCOMPARE(s.scenario.events[2].t, 120.0);
    QCOMPARE(s.actions[0].key, std::string("y_ref_offset"));
    QCOMPARE(s.actions[2].key, std::string("active_on"));
    QVERIFY(s.actions[0].t > 30.0 && s.actions[0].t <= 30.0 + 0.05 + 0.005 + 1e-9);  // the next quiet time
    QCOMPARE(s.scenario.params[P::t_end], 150.0);

    // the live score equals heavelab-cli run --score of the session's scenario, as text
    const QString scPath = dir.filePath(QStringLiteral("session-scenario.json"));
    saveScenarioFile(s.scenario, fsPath(scPath));
    const QString cli = QStringLiteral(HEAVELAB_CLI_PATH);
    QVERIFY(QFile::exists(cli));
    QProcess proc;
    proc.start(cli, {QStringLiteral("run"), QStringLiteral("--scenario"), scPath, QStringLiteral("--score"), QStringLiteral("--quiet")});
    QVERIFY(proc.waitForFinished(60000));
    QCOMPARE(proc.exitCode(), 0);
    const std::string cliScore = proc.readAllStandardOutput().toStdString();
    // (the values are compared rule by rule, exactly)
    const auto liveJ = nlohmann::json::parse(s.scoreJson), cliJ = nlohmann::json::parse(cliScore);
    QCOMPARE(liveJ["score"].get<double>(), cliJ["score"].get<double>());
    QCOMPARE(liveJ["rules"].size(), cliJ["rules"].size());
    for (const auto& lr : liveJ["rules"]) {
        bool found = false;
        for (const auto& cr : cliJ["rules"]) {
            if (cr["name"] != lr["name"]) continue;
            found = true;
            QVERIFY2(cr == lr, lr.dump().c_str());
        }
        QVERIFY2(found, lr.dump().c_str());
    }
    // and the live panel shows that score
    QCOMPARE(end.score.score, cliJ["score"].get<double>());
    qInfo("live score %.14g = heavelab-cli run --score %.14g", end.score.score, cliJ["score"].get<double>());

    // the record re-runs exactly: the model with the actions as events, bit for bit
    Rows rerun;
    runToEnd(s.scenario.params, s.scenario.events, rerun);
    QCOMPARE(rerun.v.size(), s.samples.size());
    QVERIFY(std::memcmp(rerun.v.data(), s.samples.data(), s.samples.size() * sizeof(double)) == 0);

    // open it: replay mode, the charts' record equals the live float32 record bit for bit
    const RunStore& liveStore = w->controller().runStore();
    std::vector<float> liveRows;
    for (long k = 0; k < liveStore.rows(); ++k) liveRows.insert(liveRows.end(), liveStore.row(k), liveStore.row(k) + kRowFloats);
    QCOMPARE(static_cast<long>(liveRows.size() / kRowFloats), 30001L);
    QVERIFY(w->openSession(sessionPath));
    SessionReplay* r = w->replay();
    QVERIFY(r != nullptr);
    QCOMPARE(r->duration(), 150.0);
    QCOMPARE(r->store().rows(), 30001L);
    bool same = true;
    for (long k = 0; k < 30001 && same; ++k) same = std::memcmp(r->store().row(k), &liveRows[static_cast<std::size_t>(k) * kRowFloats], kRowBytes) == 0;
    QVERIFY(same);
    QVERIFY(c->isReplay());
    QVERIFY(!c->activeButton()->isEnabled());
    // the replay console at the end equals the live console at the end
    const ConsoleReport& rep = r->consoleAt(150.0);
    QCOMPARE(rep.now.hookLoad, end.now.hookLoad);
    QCOMPARE(rep.now.wobIndicator, end.now.wobIndicator);
    QCOMPARE(rep.now.bitLoad, end.now.bitLoad);
    QCOMPARE(rep.score.score, end.score.score);
    QVERIFY(rep.score.final);
    // scrub: half way, the charts end there and the console shows that time
    r->seek(75.0);
    QCOMPARE(r->store().rows(), 15001L);
    QCOMPARE(r->consoleAt(75.0).now.t, 75.0);
    QCOMPARE(c->report().now.t, 75.0);
    // ... and so do the charts' picture and the status bar, without pressing Follow
    QVERIFY(waitUntil([&] { return chartsEndAt(*w, 75.0); }, 2000));
    QVERIFY(statusShows(*w, QStringLiteral("t = 75.00 s")));
    QVERIFY(statusShows(*w, QStringLiteral("Replay paused")));
    // play at 50x: it moves on by about 50 s per second
    r->setSpeed(50.0);
    r->play();
    QTest::qWait(300);
    r->pause();
    QVERIFY2(r->cursor() > 79.0 && r->cursor() <= 150.0, qPrintable(QString::number(r->cursor())));
    QVERIFY(waitUntil([&] { return chartsEndAt(*w, r->cursor()); }, 2000));
    QVERIFY(statusShows(*w, QStringLiteral("t = %1 s").arg(r->cursor(), 0, 'f', 2)));
    // played again from the start (the cursor was at the end): the picture starts over
    r->seek(r->duration());
    r->play();
    QTest::qWait(100);
    r->pause();
    QVERIFY(r->cursor() < 75.0);
    QVERIFY(waitUntil([&] { return chartsEndAt(*w, r->cursor()); }, 2000));

    // the debrief PDF: the score and every event label are in its text
    const QString pdf = dir.filePath(QStringLiteral("debrief.pdf"));
    QVERIFY2(w->writeDebrief(pdf), qPrintable(w->lastError()));
    QVERIFY(!w->writeDebrief(sessionPath));  // never over the session it was made from
    QProcess text;
    text.start(QStringLiteral("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    if (!text.waitForStarted(5000)) QSKIP("pdftotext (poppler-utils) is not installed");
    QVERIFY(text.waitForFinished(30000));
    const QString words = QString::fromUtf8(text.readAllStandardOutput()).simplified();
    const QString scoreText = QStringLiteral("Score: %1 / 100").arg(end.score.score, 0, 'f', 1);
    QVERIFY2(words.contains(scoreText), qPrintable(scoreText));
    for (const ScenarioEvent& e : s.scenario.events)
        QVERIFY2(words.contains(QString::fromStdString(e.label)), e.label.c_str());
    for (const ScoreLine& l : end.score.rules) QVERIFY2(words.contains(l.name), qPrintable(l.name));
    QVERIFY(words.contains(QStringLiteral("Event timeline")));
    // the values set read at the report's precision, with their units (no 16-digit numbers)
    const QRegularExpressionMatch longNumber = QRegularExpression(QStringLiteral("[0-9]\\.[0-9]{7,}|[0-9]{8,}")).match(words);
    QVERIFY2(!longNumber.hasMatch(), qPrintable(longNumber.captured()));

    w->leaveReplay();
    QVERIFY(w->replay() == nullptr);
    QVERIFY(!c->isReplay());
}

void UiConsoleTest::consoleLayoutAt1024x700() {
    QFETCH(bool, exercise);
    auto w = makeWindow(QSize(1024, 700), false);
    if (exercise) {
        // EX1: the briefing on top, six rules in the score table
        const auto before = w->controller().status().runId;
        QVERIFY(w->loadExercise(QStringLiteral("EX1")));
        QVERIFY(waitUntil([&] { return w->controller().status().runId > before; }));
    } else {
        QVERIFY(loadAndWait(*w, "A3"));
    }
    QVERIFY(runTo(*w, 5.0));
    QVERIFY(waitConsoleAt(*w, 5.0));
    w->showConsole();
    QWidget* win = w->consoleWindow();
    win->resize(1024, 700);
    QVERIFY(QTest::qWaitForWindowExposed(win));
    QTest::qWait(50);
    QCOMPARE(win->size(), QSize(1024, 700));
    ConsolePanel* c = w->consolePanel();
    std::vector<QWidget*> parts = {c->hookGauge(), c->wobGauge(), c->bitGauge(), c->sensorGauge(), c->strokeGauge(),
                                   c->acknowledgeButton(), c->slackOffButton(), c->pickUpButton(), c->activeButton(),
                                   c->retuneButton(), c->stepBox(), c->setpointLabel(), c->scorePanel()};
    for (int i = 0; i < kConsoleAlarmCount; ++i) parts.push_back(c->lamp(i));
    const QRect area = win->rect();
    std::vector<QRect> rects;
    for (QWidget* p : parts) {
        QVERIFY2(p->isVisible(), qPrintable(p->objectName()));
        const QRect g(p->mapTo(win, QPoint(0, 0)), p->size());
        QVERIFY2(area.contains(g), qPrintable(p->objectName()));
        // not squeezed below what it needs
        QVERIFY2(p->width() >= p->minimumSizeHint().width() && p->height() >= p->minimumSizeHint().height(),
                 qPrintable(QStringLiteral("%1 %2x%3 < %4x%5").arg(p->objectName()).arg(p->width()).arg(p->height())
                                .arg(p->minimumSizeHint().width()).arg(p->minimumSizeHint().height())));
        rects.push_back(g);
    }
    for (std::size_t i = 0; i < rects.size(); ++i)
        for (std::size_t j = i + 1; j < rects.size(); ++j) {
            if (parts[i]->isAncestorOf(parts[j]) || parts[j]->isAncestorOf(parts[i])) continue;
            QVERIFY2(!rects[i].intersects(rects[j]), qPrintable(parts[i]->objectName() + QStringLiteral(" overlaps ") + parts[j]->objectName()));
        }
    // button texts fit (not clipped)
    for (QPushButton* b : {c->acknowledgeButton(), c->slackOffButton(), c->pickUpButton(), c->activeButton(), c->retuneButton()})
        QVERIFY2(b->fontMetrics().horizontalAdvance(b->text()) + 12 <= b->width(), qPrintable(b->objectName()));
    // the big gauges are big: at least 20 px digits
    QVERIFY(c->hookGauge()->height() >= 200);
    QVERIFY(c->strokeGauge()->height() >= 96);
    QCOMPARE(c->briefingLabel()->isVisible(), exercise);
    if (!exercise) return;
    // the briefing: objective, what is scored, the time left (EX1 ends at 300 s)
    const QString brief = c->briefingLabel()->text();
    QVERIFY2(brief.contains(QString::fromStdString(exerciseById("EX1").description).toHtmlEscaped()), qPrintable(brief));
    QVERIFY2(brief.contains(QStringLiteral("Watch:</b> bit load within \u00b1")), qPrintable(brief));
    QVERIFY2(brief.contains(QStringLiteral("react to the actuator failure within")), qPrintable(brief));
    QVERIFY2(brief.contains(QStringLiteral("Time left:</b> 295 s")), qPrintable(brief));
    const QRect bg(c->briefingLabel()->mapTo(win, QPoint(0, 0)), c->briefingLabel()->size());
    QVERIFY(area.contains(bg));
    QVERIFY(c->briefingLabel()->height() >= c->briefingLabel()->heightForWidth(c->briefingLabel()->width()));
    // every rule of the score table in view, none scrolled away
    QTableWidget* t = c->scorePanel()->table();
    QCOMPARE(t->rowCount(), 6);
    for (int r = 0; r < t->rowCount(); ++r)
        QVERIFY2(t->viewport()->rect().contains(t->visualItemRect(t->item(r, 0))), qPrintable(t->item(r, 0)->text()));
}

void UiConsoleTest::consoleLayoutAt1024x700_data() {
    QTest::addColumn<bool>("exercise");
    QTest::newRow("scenario A3") << false;
    QTest::newRow("exercise EX1") << true;
}


void UiConsoleTest::exerciseEndsAtItsEndTime() {
    QTemporaryDir dir;
    Scenario ex = exercise();
    ex.params.set(P::t_end, 20.0);
    ex.events.clear();  // its fault comes later than the end
    ex.scoring->reactions.clear();
    ex.scoring->fromS = 5.0;  // scoring must start before the end (a file is checked for that)
    const QString exPath = dir.filePath(QStringLiteral("short-exercise.json"));
    saveScenarioFile(ex, fsPath(exPath));
    auto w = makeWindow(QSize(1200, 800), false);
    auto before = w->controller().status().runId;
    QVERIFY(w->openScenario(exPath));
    QVERIFY(waitUntil([&] { return w->controller().status().runId > before && w->controller().params() == ex.params; }));
    QVERIFY(waitUntil([&] { return w->controller().status().stopTime == 20.0; }));  // "Stop at" shows the end
    // before Start the console shows the scenario's setpoint and compensation state
    QVERIFY(waitUntil([&] { return w->controller().lastConsole().now.t == 0.0 && w->controller().lastConsole().runId > 0; }));
    QCOMPARE(w->consolePanel()->setpointLabel()->text(), QStringLiteral("60.0 kN"));
    QCOMPARE(w->consolePanel()->activeButton()->text(), QStringLiteral("Active compensation: ON"));
    w->setStopTime(kNoStopTime);  // never: the exercise still ends at 20 s
    w->setSpeed(kAsFastAsPossible);
    w->start();
    const auto pausedAtEnd = [&] {
        const RunStatus& st = w->controller().status();
        return st.state == RunState::kPaused && std::abs(st.simTime - 20.0) < 0.5 * kDt;
    };
    QVERIFY(waitUntil(pausedAtEnd, 30000));
    QVERIFY(waitConsoleAt(*w, 20.0));
    QVERIFY(w->controller().lastConsole().score.final);
    QVERIFY(w->controller().lastConsole().score.exerciseOver);
    QVERIFY2(w->consolePanel()->scorePanel()->stateText().contains(QStringLiteral("exercise over")),
             qPrintable(w->consolePanel()->scorePanel()->stateText()));
    QVERIFY(waitUntil([&] { return !w->consolePanel()->pickUpButton()->isEnabled(); }));  // no actions after the end
    QVERIFY(!w->consolePanel()->activeButton()->isEnabled());
    w->start();  // over: Start does not run it on
    QTest::qWait(300);
    QVERIFY(pausedAtEnd());
    QCOMPARE(w->controller().runStore(0).lastTime(), 20.0);

    // the same scenario without its scoring section is no exercise: it runs on past t_end
    Scenario plain = ex;
    plain.scoring.reset();
    const QString plainPath = dir.filePath(QStringLiteral("plain.json"));
    saveScenarioFile(plain, fsPath(plainPath));
    before = w->controller().status().runId;
    QVERIFY(w->openScenario(plainPath));
    QVERIFY(waitUntil([&] { return w->controller().status().runId > before; }));
    QVERIFY(runTo(*w, 25.0));

    // the command line: EX1 (t_end 300 s) with --run-for 400 stops at 300 s
    const QString ex1Path = dir.filePath(QStringLiteral("EX1.json"));
    saveScenarioFile(exerciseById("EX1"), fsPath(ex1Path));
    const QString gui = QStringLiteral(HEAVELAB_GUI_PATH);
    QVERIFY(QFile::exists(gui));
    QProcess proc;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CACHE_HOME"), dir.path());
    proc.setProcessEnvironment(env);
    proc.start(gui, {QStringLiteral("--scenario"), ex1Path, QStringLiteral("--run-for"), QStringLiteral("400"),
                     QStringLiteral("--speed"), QStringLiteral("max"), QStringLiteral("--quit")});
    QVERIFY(proc.waitForFinished(60000));
    const QString out = QString::fromUtf8(proc.readAllStandardOutput());
    QCOMPARE(proc.exitCode(), 0);
    QVERIFY2(out.contains(QStringLiteral("heavelab: t = 300.000 s")), qPrintable(out));
}

void UiConsoleTest::scoreTableShowsADashForARuleWithoutData() {
    ScorePanel p;
    ScoreSnapshot s;
    s.valid = true;
    s.rules = {{QStringLiteral("wob_band"), std::nan(""), QStringLiteral("-"), 0.0, 40.0},
               {QStringLiteral("liftoffs"), 3.0, QString(), 7.0, 10.0}};
    p.setScore(s);
    QCOMPARE(p.table()->item(0, 1)->text(), QStringLiteral("\u2013"));  // not "nan"
    QCOMPARE(p.table()->item(1, 1)->text(), QStringLiteral("3"));
    QCOMPARE(p.table()->item(1, 2)->text(), QStringLiteral("7.0 / 10"));
    // stopped before the exercise's end (a stop time): not final, the exercise goes on
    s.t = 130.0;
    s.final = true;
    p.setScore(s);
    QVERIFY2(!p.stateText().contains(QStringLiteral("final")), qPrintable(p.stateText()));
    QVERIFY2(p.stateText().contains(QStringLiteral("paused")), qPrintable(p.stateText()));
    s.t = 300.0;
    s.exerciseOver = true;
    p.setScore(s);
    QVERIFY2(p.stateText().contains(QStringLiteral("final score")), qPrintable(p.stateText()));
}

// After an exercise's timed event (EX1's actuator failure at 120 s) the model runs on without
// the actuator; the report's KPI re-run starts from the scenario's start values and applies the
// event again at its time, on every lane, and no lane is "modified" by the event.
void UiConsoleTest::reportRerunsAnExerciseFromItsStart() {
    QTemporaryDir dir;
    Scenario ex = exercise();
    ex.params.set(P::t_end, 130.0);
    const QString exPath = dir.filePath(QStringLiteral("ex1-short.json"));
    saveScenarioFile(ex, fsPath(exPath));
    auto w = makeWindow(QSize(1200, 800), false);
    QVERIFY(w->openScenario(exPath));
    QVERIFY(w->addLane(QStringLiteral("I1")));
    w->setSpeed(kAsFastAsPossible);
    w->start();
    QVERIFY(waitUntil([&] { return w->controller().status().simTime > 125.0; }, 60000));
    QCOMPARE(w->controller().params(0)[P::active_on], 0.0);  // the event has acted
    const std::vector<Scenario> lanes = reportLanes(*w);
    QCOMPARE(static_cast<int>(lanes.size()), 2);
    for (const Scenario& l : lanes) {
        QCOMPARE(l.params[P::active_on], 1.0);
        QCOMPARE(l.events.size(), ex.events.size());
        QCOMPARE(l.events.front().t, 120.0);
    }
    QCOMPARE(lanes[0].params, ex.params);
}

// The who dialog with the exercise's briefing is modal: the trainee has not started, so the run
// does not advance while it is open, and goes on where it stood once it closes.
void UiConsoleTest::briefingDialogHoldsTheRunUntilItCloses() {
    auto w = makeWindow(QSize(1200, 800), true);
    w->training()->setAsksOffscreen(true);
    w->setSpeed(1.0);
    w->start();
    QVERIFY(waitUntil([&] { return w->controller().isRunning() && w->controller().status().simTime > 0.2; }));
    double t0 = -1, t1 = -1;
    bool paused = false, seen = false;
    QTimer::singleShot(400, [&] { t0 = w->controller().status().simTime; });
    QTimer::singleShot(1400, [&] {
        t1 = w->controller().status().simTime;
        paused = w->controller().status().state == RunState::kPaused;
        if (auto* d = w->findChild<QDialog*>(QStringLiteral("sessionPeopleDialog")); d != nullptr && d->isVisible()) {
            seen = true;
            d->reject();
        }
    });
    QVERIFY(w->loadExercise(QStringLiteral("EX1")));  // returns once the dialog is closed
    QVERIFY(seen);
    QVERIFY(paused);
    QVERIFY2(t0 >= 0 && t1 == t0, qPrintable(QStringLiteral("t = %1 s, then %2 s with the dialog open").arg(t0).arg(t1)));
    QVERIFY(waitUntil([&] { return w->controller().isRunning() && w->controller().status().simTime > t1 + 0.2; }));
}

// The KPI dock's columns are headed by the scenario each lane runs: loading an exercise after a
// preset renames lane A's column.
void UiConsoleTest::kpiHeadingsNameTheLoadedExercise() {
    auto w = makeWindow(QSize(1200, 800), false);
    QVERIFY(loadAndWait(*w, "A3"));
    QTableWidget* t = w->kpiPanel()->table();
    QCOMPARE(t->horizontalHeaderItem(1)->text(), QStringLiteral("A: A3"));
    const auto before = w->controller().status().runId;
    QVERIFY(w->loadExercise(QStringLiteral("EX1")));
    QVERIFY(waitUntil([&] { return w->controller().status().runId > before; }));
    QCOMPARE(t->horizontalHeaderItem(1)->text(), QStringLiteral("A: EX1"));
}

// The console window (1024 x 700 and a title bar) is kept on the screen's work area: where it
// fits it stays; crossing the bottom it moves up by the overlap; on a smaller work area it
// shrinks to it; a panel on top pushes it down.
void UiConsoleTest::consoleWindowFitsTheWorkArea() {
    const QMargins frame{4, 28, 4, 4};
    const QRect screen(0, 0, 1280, 800);
    QCOMPARE(fittedClientGeometry(QRect(128, 73, 1024, 700), frame, screen), QRect(128, 73, 1024, 700));
    // the frame from y = 87 to 87 + 28 + 700 + 4 = 819: 19 px over, moved up by 19
    QCOMPARE(fittedClientGeometry(QRect(128, 115, 1024, 700), frame, screen), QRect(128, 96, 1024, 700));
    QCOMPARE(fittedClientGeometry(QRect(400, 50, 1024, 700), frame, screen), QRect(252, 50, 1024, 700));
    QCOMPARE(fittedClientGeometry(QRect(10, 10, 1024, 700), frame, QRect(0, 0, 1024, 600)), QRect(4, 28, 1016, 568));
    QCOMPARE(fittedClientGeometry(QRect(128, 0, 1024, 700), frame, QRect(0, 30, 1280, 770)), QRect(128, 58, 1024, 700));
    // the window's own: shown inside the work area of its screen (offscreen: 800 x 600)
    auto w = makeWindow(QSize(1200, 800), false);
    w->showConsole();
    QWidget* win = w->consoleWindow();
    QVERIFY(QTest::qWaitForWindowExposed(win));
    const QRect avail = win->screen()->availableGeometry();
    QVERIFY2(avail.contains(win->geometry().marginsAdded(kTypicalFrame)),
             qPrintable(QStringLiteral("%1,%2 %3x%4 on %5x%6").arg(win->x()).arg(win->y()).arg(win->width())
                            .arg(win->height()).arg(avail.width()).arg(avail.height())));
}

QTEST_MAIN(UiConsoleTest)
#include "ui_console_test.moc"
