// The worker's pieces without a thread or a window: the run clock (pacing, speed change, stop
// time, real-time factor) against hand-computed times, the edit plan (which lane gets which key,
// refusals), and the snapshot store (backtrack keeps no snapshot of the discarded future — lanes,
// console and log are one snapshot, dropped together).
#include <QTest>

#include <cmath>
#include <limits>
#include <vector>

#include "model/physics/params.h"
#include "model/io/scenario.h"
#include "model/run/lanes.h"
#include "ui/session/console_session.h"
#include "ui/session/edit_applier.h"
#include "ui/session/exercise_timeline.h"
#include "ui/session/lane_set.h"
#include "ui/session/run_clock.h"
#include "ui/session/session_file.h"
#include "ui/session/snapshot_store.h"
#include "ui/views/console/debrief_bounds.h"

#include <sys/stat.h>

#include <QTemporaryDir>
#include <chrono>
#include <cstring>
#include <fstream>
#include <thread>

using namespace heavelab;
using namespace heavelab::ui;

namespace {

constexpr double kDt = 0.005;
constexpr std::int64_t kMs = 1'000'000;  // ns
const double kInf = std::numeric_limits<double>::infinity();

bool near(double a, double b, double tol = 1e-12) { return std::abs(a - b) <= tol; }

Snapshot snapshotAt(SnapshotStore& store, double t, const std::string& tag) {
    Snapshot s;
    s.info.id = store.takeId();
    s.info.t = t;
    s.info.name = QString::fromStdString(tag);
    s.console.log.traineeEvents.push_back({t, {{P::active_on, 0.0}}, tag, EventSource::kTrainee});
    s.console.log.edits.push_back({t, {tag}});
    return s;
}

std::vector<int> ids(const SnapshotStore& store) {
    std::vector<int> out;
    for (const SnapshotInfo& i : store.infos()) out.push_back(i.id);
    return out;
}

}  // namespace

class UiSessionPiecesTest : public QObject {
    Q_OBJECT
private slots:
    void clockPacesBySpeedTimesWallTimeAndKeepsTheRemainder();
    void clockDropsADeficitAndCapsTheWallStep();
    void clockSpeedChangeContinuesFromTheRunsTime();
    void clockStopTimeCapsTargetsAndIsClearedOnceReached();
    void clockRealTimeFactorOverItsPeriods();
    void clockNeverPassesAnExercisesEndWhateverTheStopTime();
    void proposedEventTimeIsTheNextFreeSecondInsideTheExercise();
    void editPlanSendsSeaKeysToEveryLaneOthersToTheirOwn();
    void editPlanCollectsRefusalsAndIgnoresMissingLanes();
    void backtrackLeavesNoSnapshotOfTheDiscardedFuture();
    void consoleStateRoundTrips();
    void laneMarkerHistoryStaysBounded();
    void sessionFileRefusesHostileHeadersAndNonRegularFiles();
    void debriefGroupsCloseEventsAndCutsLongLabels();
};

void UiSessionPiecesTest::clockPacesBySpeedTimesWallTimeAndKeepsTheRemainder() {
    RunClock c;
    c.setSpeed(2.0, 0.0);
    c.start(0.0, kDt, 0);
    QCOMPARE(c.intervalMs(), 15);
    const RunClock::Tick t1 = c.beginTick(15 * kMs);
    QVERIFY(near(t1.target, 2.0 * 0.015));        // 0.03 s
    QCOMPARE(t1.deadlineNs, 15 * kMs + 12 * kMs);  // paced: 12 ms of CPU per tick
    // the run stopped half an interval short of the target (its last grid point): the
    // remainder is kept, the next target goes on from 0.03
    c.endTick(t1, 0.03 - 0.5 * kDt, kDt);
    const RunClock::Tick t2 = c.beginTick(30 * kMs);
    QVERIFY2(near(t2.target, 0.03 + 0.03), qPrintable(QString::number(t2.target, 'g', 17)));
}

void UiSessionPiecesTest::clockDropsADeficitAndCapsTheWallStep() {
    RunClock c;
    c.start(0.0, kDt, 0);
    const RunClock::Tick t1 = c.beginTick(15 * kMs);  // 1x: 0.015
    // the CPU budget stopped the run at 0.005, 0.01 s (two intervals) short: dropped
    c.endTick(t1, 0.005, kDt);
    QVERIFY(near(c.beginTick(30 * kMs).target, 0.005 + 0.015));
    // a 2 s stall counts as 0.1 s of wall time (no catching up)
    c.endTick({0.02, 0}, 0.02, kDt);
    QVERIFY(near(c.beginTick(2030 * kMs).target, 0.02 + 0.1));
}

void UiSessionPiecesTest::clockSpeedChangeContinuesFromTheRunsTime() {
    RunClock c;
    c.start(0.0, kDt, 0);
    (void)c.beginTick(15 * kMs);
    c.setSpeed(4.0, 0.5);  // the run is at 0.5 s
    QVERIFY(near(c.beginTick(30 * kMs).target, 0.5 + 4.0 * 0.015));
    c.setSpeed(0.0, 0.5);  // not a speed: 1x
    QCOMPARE(c.speed(), 1.0);
    c.setSpeed(kInf, 0.5);  // as fast as possible: no pause between ticks, up to the stop time
    QVERIFY(c.fastest());
    QCOMPARE(c.intervalMs(), 0);
    c.setStopTime(10.0);
    const RunClock::Tick t = c.beginTick(45 * kMs);
    QCOMPARE(t.target, 10.0);
    QCOMPARE(t.deadlineNs, 45 * kMs + 15 * kMs);
    c.endTick(t, 3.0, kDt);  // as far as the budget went: the next tick goes on from there
    QCOMPARE(c.beginTick(60 * kMs).target, 10.0);
}

void UiSessionPiecesTest::clockStopTimeCapsTargetsAndIsClearedOnceReached() {
    RunClock c;
    c.setStopTime(2.0);
    c.setSpeed(100.0, 0.0);
    c.start(1.9, kDt, 0);
    QCOMPARE(c.beginTick(15 * kMs).target, 2.0);  // 1.9 + 1.5 capped
    QVERIFY(c.atStop(2.0 - 0.5 * kDt, kDt));
    QVERIFY(!c.atStop(2.0 - 0.6 * kDt, kDt));
    // "Step": 0.1 s on (at least one dt), not beyond the stop time, on the grid
    QVERIFY(near(c.stepTarget(1.5, kDt), 1.6, 1e-9));
    QVERIFY(near(c.stepTarget(1.95, kDt), 2.0, 1e-9));
    QVERIFY(near(c.stepTarget(0.0, 0.25), 0.25, 1e-12));
    // starting again at the stop time runs on without one
    c.start(2.0, kDt, 20 * kMs);
    QCOMPARE(c.stopTime(), kInf);
    c.setStopTime(-1.0);
    QCOMPARE(c.stopTime(), kInf);
}

void UiSessionPiecesTest::clockRealTimeFactorOverItsPeriods() {
    RunClock c;
    c.start(0.0, kDt, 0);
    c.measure(0.05, 50 * kMs);  // before the first 100 ms: no figure yet
    QCOMPARE(c.realTimeFactor(), 0.0);
    c.measure(0.2, 100 * kMs);  // 0.2 s in 0.1 s
    QVERIFY(near(c.realTimeFactor(), 2.0));
    c.measure(1.0, 400 * kMs);  // from now on over 500 ms: not yet
    QVERIFY(near(c.realTimeFactor(), 2.0));
    c.measure(1.7, 600 * kMs);  // 1.5 s in 0.5 s
    QVERIFY(near(c.realTimeFactor(), 3.0));
    c.rearm(0.0, 700 * kMs);  // a restart: the figure stays until the next period
    c.measure(0.5, 1200 * kMs);
    QVERIFY(near(c.realTimeFactor(), 1.0));
}

void UiSessionPiecesTest::editPlanSendsSeaKeysToEveryLaneOthersToTheirOwn() {
    Params a, b;
    b.set(P::W_bit, 70000.0);
    b = onTheSeaOf(b, a);
    Params aNow = a;  // lane A runs with an event applied (not in its base)
    aNow.set(P::active_on, 0.0);
    const std::vector<ParamEdit> edits{{1, P::heave_amp, 1.5},     // the sea: every lane
                                       {1, P::ks2, -0.8},          // lane B only
                                       {0, P::y_ref_offset, 0.01}};  // lane A only
    const EditPlan plan = planEdits(edits, {aNow, b}, {a, b});
    QVERIFY(plan.any());
    QVERIFY(plan.refused.isEmpty());
    QCOMPARE(plan.lanes.size(), std::size_t{2});
    const LaneEdits& la = plan.lanes[0];
    const LaneEdits& lb = plan.lanes[1];
    QCOMPARE(la.keys, (QStringList{QStringLiteral("heave_amp"), QStringLiteral("y_ref_offset")}));
    QCOMPARE(lb.keys, (QStringList{QStringLiteral("heave_amp"), QStringLiteral("ks2")}));
    QCOMPARE(la.next[P::heave_amp], 1.5);
    QCOMPARE(la.next[P::y_ref_offset], 0.01);
    QCOMPARE(la.next[P::active_on], 0.0);      // params keep the event
    QCOMPARE(la.nextBase[P::active_on], 1.0);  // base does not
    QCOMPARE(la.nextBase[P::heave_amp], 1.5);
    QCOMPARE(la.next[P::ks2], a[P::ks2]);
    QCOMPARE(lb.next[P::ks2], -0.8);
    QCOMPARE(lb.next[P::heave_amp], 1.5);
    QCOMPARE(lb.next[P::y_ref_offset], b[P::y_ref_offset]);
    QCOMPARE(lb.next[P::W_bit], 70000.0);
    QCOMPARE(lb.set.size(), std::size_t{2});
    QCOMPARE(lb.set[1].first, P::ks2);
    QCOMPARE(lb.set[1].second, -0.8);
}

void UiSessionPiecesTest::editPlanCollectsRefusalsAndIgnoresMissingLanes() {
    const Params p;
    const std::vector<ParamEdit> edits{{0, P::W_bit, -5.0},   // below its range
                                       {2, P::ks2, -0.8},     // no lane C
                                       {0, P::kh, 1e20}};     // above its range
    const EditPlan plan = planEdits(edits, {p, p}, {p, p});
    QVERIFY(!plan.any());
    QCOMPARE(plan.refused.count(QLatin1Char('\n')), 1);  // one line per refused edit
    QVERIFY(plan.refused.contains(QStringLiteral("W_bit")));
    QVERIFY(plan.refused.contains(QStringLiteral("kh")));
    QCOMPARE(plan.lanes[0].next, p);
    QCOMPARE(plan.lanes[1].next, p);
}

void UiSessionPiecesTest::backtrackLeavesNoSnapshotOfTheDiscardedFuture() {
    SnapshotStore store;
    for (const auto& [t, tag] : std::vector<std::pair<double, std::string>>{{1.0, "s1"}, {2.0, "s2"}, {3.0, "s3"}})
        store.add(snapshotAt(store, t, tag));
    QCOMPARE(ids(store), (std::vector<int>{1, 2, 3}));
    store.backtrackTo(2);
    // snapshot 3 belonged to the future given up: its lanes, console and log are gone together
    QCOMPARE(ids(store), (std::vector<int>{1, 2}));
    QCOMPARE(store.size(), std::size_t{2});
    QVERIFY(store.find(3) == nullptr);
    QCOMPARE(store.find(2)->console.log.traineeEvents.front().label, std::string("s2"));
    // a new future from t = 2, then back to the first snapshot: nothing after t = 1 survives
    store.add(snapshotAt(store, 2.5, "s4"));
    QCOMPARE(ids(store), (std::vector<int>{1, 2, 4}));
    store.backtrackTo(1);
    QCOMPARE(ids(store), (std::vector<int>{1}));
    QVERIFY(store.find(2) == nullptr && store.find(4) == nullptr);
    QCOMPARE(store.find(1)->console.log.edits.front().keys.front(), std::string("s1"));
    store.backtrackTo(99);  // unknown: nothing changes
    QCOMPARE(store.size(), std::size_t{1});
    QCOMPARE(store.takeId(), 5);  // ids are not reused
    store.clear();
    QCOMPARE(store.size(), std::size_t{0});
}

void UiSessionPiecesTest::consoleStateRoundTrips() {
    ConsoleSession console;
    ConsoleState then;
    then.log.traineeEvents.push_back({4.0, {{P::active_on, 0.0}}, "off", EventSource::kTrainee});
    then.log.edits.push_back({2.0, {"ks2"}});
    console.restore(then);
    QCOMPARE(console.log(), then.log);
    QVERIFY(console.isTrainees({4.0, {{P::active_on, 0.0}}, "off", EventSource::kTrainee}));
    QVERIFY(!console.isTrainees({4.0, {{P::active_on, 1.0}}, "on", EventSource::kTrainee}));
    const ConsoleState saved = console.capture();
    QVERIFY(saved.feed == nullptr);  // no scored scenario started: no feed
    console.clearLog();
    console.addEdit({5.0, {"kh"}});
    QCOMPARE(console.log().edits.size(), std::size_t{1});
    console.restore(saved);
    QCOMPARE(console.log(), then.log);
}

void UiSessionPiecesTest::clockNeverPassesAnExercisesEndWhateverTheStopTime() {
    RunClock c;
    c.setEndTime(300.0);
    c.setSpeed(kAsFastAsPossible, 0.0);
    c.start(0.0, kDt, 0);
    QCOMPARE(c.beginTick(1 * kMs).target, 300.0);  // no stop time: the end
    QCOMPARE(c.effectiveStop(), 300.0);
    c.setStopTime(400.0);  // later than the end: the end still holds
    QCOMPARE(c.beginTick(2 * kMs).target, 300.0);
    c.setStopTime(120.0);  // earlier: the stop time first
    QCOMPARE(c.beginTick(3 * kMs).target, 120.0);
    QVERIFY(c.atStop(120.0, kDt));
    QVERIFY(!c.atEnd(120.0, kDt));
    c.start(120.0, kDt, 4 * kMs);  // Start at the stop time clears it, not the end
    QCOMPARE(c.beginTick(5 * kMs).target, 300.0);
    QVERIFY(c.atEnd(300.0 - 0.4 * kDt, kDt));
    QCOMPARE(c.stepTarget(300.0, kDt), 300.0);  // Step does not pass it either
    c.setEndTime(kNoStopTime);  // a plain scenario: open-ended again
    QVERIFY(std::isinf(c.effectiveStop()));
}

void UiSessionPiecesTest::proposedEventTimeIsTheNextFreeSecondInsideTheExercise() {
    const std::vector<ScenarioEvent> timeline{{130.0, {{P::active_on, 0.0}}, "a"}, {131.5, {{P::F1, 1e4}}, "b"}};
    QCOMPARE(nextFreeEventTime(12.3, 300.0, timeline), 23.0);    // 10 s ahead, whole second
    QCOMPARE(nextFreeEventTime(119.2, 300.0, timeline), 133.0);  // 130, 131, 132 lie within 1 s of events
    QCOMPARE(nextFreeEventTime(295.0, 300.0, timeline), 300.0);  // never past the end
    QCOMPARE(nextFreeEventTime(417.0, 300.0, timeline), 300.0);
    QCOMPARE(nextFreeEventTime(-1.0, 300.0, {}), 10.0);
}

// A run at full speed marks a stroke reversal every half heave period, day after day: the lane
// keeps the latest Lane::kMaxHistory markers (as the charts' store does), counts the dropped
// ones, and a snapshot's marker count still truncates to the right marker.
void UiSessionPiecesTest::laneMarkerHistoryStaysBounded() {
    Lane l;
    const std::size_t total = Lane::kMaxHistory * 2 + 123;
    std::size_t atSnapshot = 0;
    for (std::size_t i = 0; i < total; ++i) {
        Marker m;
        m.t = 0.005 * static_cast<double>(i);
        l.mark(m);
        if (i + 1 == total - 1000) atSnapshot = l.markCount();
    }
    QVERIFY(l.history.size() <= Lane::kMaxHistory);
    QVERIFY(l.history.size() >= Lane::kMaxHistory * 3 / 4);
    QCOMPARE(l.markCount(), total);
    QCOMPARE(l.history.back().t, 0.005 * static_cast<double>(total - 1));
    QCOMPARE(l.history.front().t, 0.005 * static_cast<double>(l.historyDropped));
    // back to a snapshot 1000 markers ago: its last marker is the one it had then
    l.truncateHistory(atSnapshot);
    QCOMPARE(l.markCount(), atSnapshot);
    QCOMPARE(l.history.back().t, 0.005 * static_cast<double>(atSnapshot - 1));
    // a snapshot older than everything kept: nothing of the history is left
    l.truncateHistory(l.historyDropped / 2);
    QVERIFY(l.history.empty());
    l.clearHistory();
    QCOMPARE(l.markCount(), std::size_t{0});
}

namespace {

// A three-row session of A3 (0 .. 0.01 s) with one trainee event.
SessionData smallSession() {
    SessionData d;
    d.scenario = presetById("A3");
    d.scenario.params.set(P::t_end, 0.01);
    d.scenario.params.set(P::t_win0, 0.0);
    d.scenario.events = {{0.005, {{P::active_on, 0.0}}, "off", EventSource::kTrainee}};
    d.eventSources = {"trainee"};
    d.dt = d.scenario.params[P::dt_out];
    d.rows = 3;
    d.samples.assign(3 * SessionData::columns(), 1.5);
    return d;
}

std::string refusal(const std::string& bytes) {
    try {
        sessionFromBytes(bytes, "s.hlsession");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(accepted)";
}

// The same bytes with the header replaced (its length field and the checksum follow it).
std::string withHeader(const std::string& bytes, const std::string& header) {
    std::uint64_t n = 0;
    std::memcpy(&n, bytes.data() + 24, 8);
    std::string out = bytes.substr(0, 24);
    const std::uint64_t m = header.size();
    out.append(reinterpret_cast<const char*>(&m), 8);
    out += header;
    out += bytes.substr(kSessionPreambleBytes + n);
    return out;
}

}  // namespace

void UiSessionPiecesTest::sessionFileRefusesHostileHeadersAndNonRegularFiles() {
    const std::string bytes = sessionToBytes(smallSession());
    QCOMPARE(refusal(bytes), std::string("(accepted)"));
    std::uint64_t h = 0;
    std::memcpy(&h, bytes.data() + 24, 8);
    const std::string header = bytes.substr(kSessionPreambleBytes, h);

    // a changed digit in the header: the checksum covers it (D_sea 1200 -> 1300)
    std::string edited = header;
    const auto at = edited.find("\"D_sea\": 1200");
    QVERIFY(at != std::string::npos);
    edited[at + 10] = '3';
    QVERIFY2(refusal(withHeader(bytes, edited)).find("header or record checksum mismatch") != std::string::npos,
             refusal(withHeader(bytes, edited)).c_str());
    // 100 000 nested arrays: refused by the depth limit, no stack overflow
    const std::string deep = "{\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}";
    const std::string m1 = refusal(withHeader(bytes, deep));
    QVERIFY2(m1.find("nested deeper than 32 levels") != std::string::npos, m1.c_str());
    // a key twice, an unknown event source
    std::string dup = header;
    dup.insert(1, "\"format\": \"heavelab-session\",");
    const std::string m2 = refusal(withHeader(bytes, dup));
    QVERIFY2(m2.find("duplicate key \"format\"") != std::string::npos, m2.c_str());
    std::string robot = header;
    robot.replace(robot.find("\"trainee\"", robot.find("\"event_sources\"")), 9, "\"robot\"");
    const std::string m3 = refusal(withHeader(bytes, robot));
    QVERIFY2(m3.find("\"event_sources\" holds \"robot\"; allowed: \"scenario\", \"instructor\", \"trainee\"") !=
                 std::string::npos,
             m3.c_str());
    for (const std::string& m : {m1, m2, m3}) QVERIFY2(m.find('\n') == std::string::npos, m.c_str());

    // a FIFO without a writer is refused at once (opening it would wait); /dev/zero by its kind
    QTemporaryDir dir;
    const std::string fifo = dir.filePath(QStringLiteral("pipe.hlsession")).toStdString();
    QCOMPARE(::mkfifo(fifo.c_str(), 0600), 0);
    const auto t0 = std::chrono::steady_clock::now();
    for (const std::string& path : {fifo, std::string("/dev/zero")}) {
        try {
            loadSessionFile(path);
            QFAIL("accepted");
        } catch (const std::invalid_argument& e) {
            QVERIFY2(std::string(e.what()).find("is not a regular file") != std::string::npos, e.what());
        }
    }
    QVERIFY(std::chrono::steady_clock::now() - t0 < std::chrono::seconds(2));
}

void UiSessionPiecesTest::debriefGroupsCloseEventsAndCutsLongLabels() {
    // by hand: window 30 s, a group takes the times within 60 s of its first
    const auto g = groupDebriefEvents({10, 50, 75, 76, 200, 250, 290}, 30.0, 300.0);
    QCOMPARE(g.size(), std::size_t{4});
    QCOMPARE(g[0].first, std::size_t{0});
    QCOMPARE(g[0].last, std::size_t{1});  // 10, 50 (75 > 10 + 60)
    QCOMPARE(g[0].t0, 0.0);
    QCOMPARE(g[0].t1, 80.0);
    QCOMPARE(g[1].first, std::size_t{2});
    QCOMPARE(g[1].last, std::size_t{3});  // 75, 76
    QCOMPARE(g[2].last, std::size_t{5});  // 200, 250: 170 .. 280 s
    QCOMPARE(g[2].t0, 170.0);
    QCOMPARE(g[2].t1, 280.0);
    QCOMPARE(g[3].first, std::size_t{6});  // 290 alone, its span clipped at the end
    QCOMPARE(g[3].t1, 300.0);
    // 4000 events a quarter second apart: at most the bound of groups
    std::vector<double> many;
    for (int i = 0; i < 4000; ++i) many.push_back(i * 0.25);
    const auto b = groupDebriefEvents(many, 30.0, 1000.0);
    QCOMPARE(b.size(), kMaxDebriefChartGroups);
    QCOMPARE(b[0].last, std::size_t{240});  // 0 .. 60 s at 0.25 s
    // a 3 MB label: cut with an ellipsis
    const QString label = debriefLabel(QString(3 << 20, QLatin1Char('x')));
    QCOMPARE(label.size(), kMaxDebriefLabelChars);
    QCOMPARE(label.back(), QChar(0x2026));
    QCOMPARE(debriefLabel(QStringLiteral("seal wear")), QStringLiteral("seal wear"));
}

QTEST_GUILESS_MAIN(UiSessionPiecesTest)
#include "ui_session_pieces_test.moc"
