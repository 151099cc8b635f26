// The instructor station: the live worker applies a scenario's events at exactly their
// times (the live record equals the model's run with the same events, sample for sample, and the
// CSV export equals heavelab-cli's byte for byte); a fault triggered now is logged and marked at
// the sample time with its keys; a repaired fault's keys return to the start values, the fault
// list's hot keys select, trigger and repair; timeline edits round-trip through a saved v2 file; a backtrack
// to a snapshot continues bit for bit as the first pass did; events are marked on all charts.
#include <QFile>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <vector>

#include "model/io/csv_writer.h"
#include "model/training/faults.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "ui/session/messages.h"
#include "ui/session/run_store.h"
#include "ui/session/sim_controller.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/event_log_panel.h"
#include "ui/views/instructor_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "cli_process.h"
#include "ui_test_util.h"

using namespace heavelab;
using namespace heavelab::ui;
using heavelab::ui::test::heavelabCliCsv;
using heavelab::ui::test::kDt;
using heavelab::ui::test::loadAndWait;
using heavelab::ui::test::runTo;
using heavelab::ui::test::waitUntil;

namespace {

std::unique_ptr<MainWindow> makeWindow() { return heavelab::ui::test::makeWindow(QSize(1600, 1000), false); }

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A3 with two events: seal wear (F1 doubled) at t = 1.5 s and the actuator failing between two
// samples (t = 2.5025 s), run to 4 s.
Scenario a3WithEvents() {
    Scenario s = presetById("A3");
    s.id = "a3-events";
    s.title = "A3 with two events";
    s.params.set(P::t_end, 4.0);
    ScenarioEvent wear;
    wear.t = 1.5;
    wear.set = {{P::F1, 2.0 * s.params[P::F1]}};
    wear.label = "seal wear";
    ScenarioEvent fail;
    fail.t = 2.5025;
    fail.set = {{P::active_on, 0.0}};
    fail.label = "actuator failure";
    s.events = {wear, fail};
    return s;
}

// Every sample as the run record stores it (float32 of each signal-table column).
struct FloatRows : SampleSink {
    std::vector<std::vector<float>> rows;
    void onSample(const Sample& s) override {
        std::vector<float> r;
        for (const SignalSpec& spec : signalTable()) r.push_back(static_cast<float>(spec.read(s)));
        rows.push_back(std::move(r));
    }
};

// Rows [k0, k1) of a lane's record, bit patterns of every signal.
std::vector<float> recordRows(const RunStore& st, long k0, long k1) {
    std::vector<float> out;
    for (long k = k0; k < k1; ++k) {
        const float* r = st.row(k);
        if (r == nullptr) return {};
        out.insert(out.end(), r, r + kSignalCount);
    }
    return out;
}

bool bitEqual(const std::vector<float>& a, const std::vector<float>& b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}

bool hasLine(const std::vector<std::pair<double, QString>>& lines, double t, const QString& label) {
    for (const auto& [lt, l] : lines)
        if (std::abs(lt - t) < 1e-12 && l == label) return true;
    return false;
}

}  // namespace

class UiInstructorTest : public QObject {
    Q_OBJECT
private slots:
    void eventsApplyLiveAtExactTimes();
    void triggerNowLogsAMarkerAtTheSampleTime();
    void repairAndHotKeysOfTheFaultList();
    void timelineEditsRoundTripThroughSave();
    void backtrackContinuesBitForBit();
    void exercisesMenuLoadsTheExamples();
};

void UiInstructorTest::eventsApplyLiveAtExactTimes() {
    QTemporaryDir dir;
    const Scenario sc = a3WithEvents();
    const QString file = dir.filePath(QStringLiteral("a3-events.json"));
    saveScenarioFile(sc, std::filesystem::path(file.toStdString()));

    auto w = makeWindow();
    QVERIFY(w->openScenario(file));
    QVERIFY(waitUntil([&] { return w->controller().params()[P::t_end] == 4.0; }));
    QVERIFY(runTo(*w, 4.0));

    // the live record = the model's run with the same events, every sample, every signal
    FloatRows ref;
    runToEnd(sc.params, sc.events, ref);
    QCOMPARE(static_cast<long>(ref.rows.size()), 801L);
    const RunStore& st = w->controller().runStore();
    QCOMPARE(st.rows(), 801L);
    std::vector<float> flat;
    for (const auto& r : ref.rows) flat.insert(flat.end(), r.begin(), r.end());
    QVERIFY2(bitEqual(recordRows(st, 0, 801), flat), "live record differs from the model's run with events");
    // the events changed the run: without them the actuator force at 3.5 s is another
    FloatRows plain;
    runToEnd(sc.params, plain);
    const auto fa = static_cast<std::size_t>(Sig::act_force);
    QVERIFY(std::abs(plain.rows[700][fa] - st.row(700)[fa]) > 100.0f);
    // the model now runs with the events' keys; the document keeps the start values
    QCOMPARE(w->controller().params()[P::active_on], 0.0);
    QCOMPARE(w->controller().params()[P::F1], 2.0 * sc.params[P::F1]);
    QCOMPARE(w->document().params()[P::active_on], 1.0);
    QVERIFY(!w->document().isModified());

    // both events in the log and on all four charts, at their exact times
    QVERIFY(waitUntil([&] { return w->eventLog()->rowCount() == 2; }));
    QCOMPARE(w->eventLog()->rowTime(0), 1.5);
    QCOMPARE(w->eventLog()->rowTime(1), 2.5025);
    QCOMPARE(w->eventLog()->rowText(1, 3), QStringLiteral("actuator failure"));
    QCOMPARE(w->eventLog()->rowText(1, 4), QStringLiteral("active_on=0"));
    w->plotPanel()->setView(0.0, 4.0);
    w->plotPanel()->refreshNow();
    QCOMPARE(w->plotPanel()->chartCount(), 4);
    for (int c = 0; c < 4; ++c) {
        QVERIFY(hasLine(w->plotPanel()->chart(c)->exerciseLines(), 1.5, QStringLiteral("seal wear")));
        QVERIFY(hasLine(w->plotPanel()->chart(c)->exerciseLines(), 2.5025, QStringLiteral("actuator failure")));
    }

    // the CSV export = heavelab-cli run --scenario, byte for byte
    const QString csv = dir.filePath(QStringLiteral("ui.csv"));
    QSignalSpy done(w.get(), &MainWindow::csvExportFinished);
    w->exportCsv(csv);
    QVERIFY(done.wait(10000));
    QVERIFY(done.last().at(0).toBool());
    const QByteArray cli = heavelabCliCsv({QStringLiteral("--scenario"), file},
                                          dir.filePath(QStringLiteral("cli.csv")));
    QVERIFY2(!cli.isEmpty(), "heavelab-cli run failed");
    QVERIFY2(cli == readAll(csv), "UI CSV differs from heavelab-cli's");

    // Reset replays the exercise: start values back, the events apply again at their times
    w->reset();
    QVERIFY(waitUntil([&] { return w->controller().params()[P::active_on] == 1.0 && w->controller().runStore().rows() == 1; }));
    QVERIFY(runTo(*w, 4.0));
    QVERIFY2(bitEqual(recordRows(w->controller().runStore(), 0, 801), flat), "the run after Reset differs");
}

void UiInstructorTest::triggerNowLogsAMarkerAtTheSampleTime() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 1.0));
    InstructorPanel* ip = w->instructorPanel();
    ip->selectFault(FaultId::kSealWear);
    QCOMPARE(ip->faultSize(), faultSpec(FaultId::kSealWear).defaultSize);  // the default size
    const double f1 = w->controller().params()[P::F1];
    QTest::mouseClick(ip->triggerButton(), Qt::LeftButton);
    QVERIFY(waitUntil([&] { return w->eventLog()->rowCount() == 1; }));
    QCOMPARE(w->eventLog()->rowTime(0), 1.0);  // the sample time at which it was applied
    QCOMPARE(w->eventLog()->rowText(0, 2), QStringLiteral("event"));
    QCOMPARE(w->eventLog()->rowText(0, 3), qstr(faultSpec(FaultId::kSealWear).name));
    const double want = f1 * faultSpec(FaultId::kSealWear).defaultSize;
    QCOMPARE(w->eventLog()->rowText(0, 4), QStringLiteral("F1=%1").arg(qstr(formatValue(want))));
    QVERIFY(waitUntil([&] { return w->controller().params()[P::F1] == want; }));
    QCOMPARE(w->document().params()[P::F1], f1);  // not a change of the scenario
    QVERIFY(!w->document().isModified());
    w->plotPanel()->setView(0.0, 2.0);
    w->plotPanel()->refreshNow();
    for (int c = 0; c < w->plotPanel()->chartCount(); ++c)
        QVERIFY(hasLine(w->plotPanel()->chart(c)->exerciseLines(), 1.0, qstr(faultSpec(FaultId::kSealWear).name)));

    // a live edit is logged too, at the sample time where the worker applied it
    QVERIFY(runTo(*w, 1.5));
    w->controller().postEdit(P::c1, 2.0 * w->controller().params()[P::c1]);
    QVERIFY(waitUntil([&] { return w->eventLog()->rowCount() == 2; }));
    QCOMPARE(w->eventLog()->rowTime(1), 1.5);
    QCOMPARE(w->eventLog()->rowText(1, 2), QStringLiteral("edit"));
    QVERIFY(w->eventLog()->rowText(1, 4).startsWith(QStringLiteral("c1=")));
    w->plotPanel()->setView(0.0, 2.0);
    w->plotPanel()->refreshNow();
    for (int c = 0; c < w->plotPanel()->chartCount(); ++c)
        QVERIFY(hasLine(w->plotPanel()->chart(c)->eventLines(), 1.5, QStringLiteral("c1")));

    // Reset: the fault is undone (it was not part of the exercise), the edit stays
    w->reset();
    QVERIFY(waitUntil([&] { return w->controller().params()[P::F1] == f1 && w->eventLog()->rowCount() == 0; }));
}

void UiInstructorTest::repairAndHotKeysOfTheFaultList() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 1.0));
    w->activateWindow();
    InstructorPanel* ip = w->instructorPanel();
    // Ctrl+6 selects the 6th fault (the sensor dropout), Ctrl+Return triggers it
    QCOMPARE(faultTable()[5].id, FaultId::kSensorDropout);
    QTest::keyClick(w.get(), Qt::Key_6, Qt::ControlModifier);
    QCOMPARE(ip->selectedFault(), FaultId::kSensorDropout);
    QVERIFY(ip->repairButton()->isEnabled());
    QTest::keyClick(w.get(), Qt::Key_Return, Qt::ControlModifier);
    QVERIFY(waitUntil([&] { return w->controller().params()[P::sensor_hold] == 1.0; }));
    QVERIFY(runTo(*w, 1.5));
    // Ctrl+Shift+Return repairs it: the sensor reconnected at the sample time, logged as the repair
    QTest::keyClick(w.get(), Qt::Key_Return, Qt::ControlModifier | Qt::ShiftModifier);
    QVERIFY(waitUntil([&] { return w->controller().params()[P::sensor_hold] == 0.0 && w->eventLog()->rowCount() == 2; }));
    QCOMPARE(w->eventLog()->rowTime(1), 1.5);
    QCOMPARE(w->eventLog()->rowText(1, 3), QStringLiteral("repair: heave-sensor dropout"));
    QCOMPARE(w->eventLog()->rowText(1, 4), QStringLiteral("sensor_hold=0"));
    // the air-bank valve reopened: V0 back to the scenario's start value
    const double v0 = w->document().params()[P::V0];
    QVERIFY(w->triggerFault(FaultId::kAirBankIsolation, 0.2));
    QVERIFY(waitUntil([&] { return w->controller().params()[P::V0] != v0; }));
    ip->selectFault(FaultId::kAirBankIsolation);
    QTest::mouseClick(ip->repairButton(), Qt::LeftButton);
    QVERIFY(waitUntil([&] { return w->controller().params()[P::V0] == v0; }));
    // a fault without a physical repair: the button is off, Ctrl+0 selects the 10th fault
    QTest::keyClick(w.get(), Qt::Key_0, Qt::ControlModifier);
    QCOMPARE(ip->selectedFault(), faultTable()[9].id);
    ip->selectFault(FaultId::kSealWear);
    QVERIFY(!ip->repairButton()->isEnabled());
}

void UiInstructorTest::timelineEditsRoundTripThroughSave() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(!w->document().isModified());
    QVERIFY(w->addFaultToExercise(FaultId::kActuatorFailure, 0, 30.0));
    QVERIFY(w->addFaultToExercise(FaultId::kSealWear, 3.0, 10.0));
    QVERIFY(w->document().isModified());
    QCOMPARE(w->document().events().size(), std::size_t{2});
    QCOMPARE(w->document().events()[0].t, 10.0);  // sorted by time
    QTableWidget* tl = w->instructorPanel()->timelineTable();
    QCOMPARE(tl->rowCount(), 2);
    // move the actuator failure to t = 20 s by editing its time, rename the seal wear
    tl->item(1, 0)->setText(QStringLiteral("20"));
    QCOMPARE(w->document().events()[1].t, 20.0);
    tl->item(0, 1)->setText(QStringLiteral("worn seal"));
    QCOMPARE(w->document().events()[0].label, std::string("worn seal"));
    // an event the model refuses (beyond t_end) leaves the timeline as it was
    tl->item(1, 0)->setText(QStringLiteral("1e5"));
    QCOMPARE(w->document().events()[1].t, 20.0);
    QCOMPARE(tl->item(1, 0)->text(), QStringLiteral("20.000"));
    // add a third and delete it again
    QVERIFY(w->addFaultToExercise(FaultId::kSensorDropout, 0, 25.0));
    QCOMPARE(tl->rowCount(), 3);
    tl->setCurrentCell(2, 0);
    QTest::mouseClick(w->instructorPanel()->deleteEventButton(), Qt::LeftButton);
    QCOMPARE(w->document().events().size(), std::size_t{2});

    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("exercise.json"));
    QVERIFY(w->saveScenario(file));
    const Scenario back = loadScenarioFile(std::filesystem::path(file.toStdString()));
    QCOMPARE(back.events.size(), std::size_t{2});
    QVERIFY(back.events == w->document().events());
    QCOMPARE(back.events[0].t, 10.0);
    QCOMPARE(back.events[0].label, std::string("worn seal"));
    QCOMPARE(back.events[0].set.size(), std::size_t{1});
    QCOMPARE(back.events[0].set[0].first, P::F1);
    QCOMPARE(back.events[0].set[0].second, 3.0 * presetById("A3").params[P::F1]);
    QCOMPARE(back.events[1].t, 20.0);
    QCOMPARE(back.events[1].set[0].first, P::active_on);
    QCOMPARE(back.events[1].set[0].second, 0.0);
    QVERIFY(readAll(file).contains("\"events\""));
    QVERIFY(!w->document().isModified());  // saved: the file is the document now
    // and the saved file opens with the same timeline
    QVERIFY(w->openScenario(file));
    QVERIFY(w->document().events() == back.events);
    QCOMPARE(w->instructorPanel()->timelineTable()->rowCount(), 2);
}

void UiInstructorTest::backtrackContinuesBitForBit() {
    // A3 with an event at t2 = 2.5025 s; snapshot at t1 = 1 s; first pass to 3 s
    QTemporaryDir dir;
    const Scenario sc = a3WithEvents();
    const QString file = dir.filePath(QStringLiteral("a3-events.json"));
    saveScenarioFile(sc, std::filesystem::path(file.toStdString()));
    auto w = makeWindow();
    QVERIFY(w->openScenario(file));
    QVERIFY(waitUntil([&] { return w->controller().params()[P::t_end] == 4.0; }));
    QVERIFY(runTo(*w, 1.0));
    w->takeSnapshot(QStringLiteral("before the failure"));
    QVERIFY(waitUntil([&] { return w->controller().snapshots().size() == 1; }));
    QCOMPARE(w->controller().snapshots()[0].t, 1.0);
    QCOMPARE(w->instructorPanel()->snapshotList()->count(), 1);
    QVERIFY(runTo(*w, 3.0));
    const RunStore& st = w->controller().runStore();
    const std::vector<float> first = recordRows(st, 0, 601);
    QCOMPARE(first.size(), std::size_t{601} * kSignalCount);
    const auto bit = static_cast<std::size_t>(Sig::bit_load);
    const float bitAt3 = first[600 * kSignalCount + bit];
    const auto runBefore = w->controller().status().runId;
    // the snapshot re-initialised CVODE at 1 s; the run is still the model's run with events
    FloatRows ref;
    {
        Params p = sc.params;
        p.set(P::t_end, 3.0);
        runToEnd(p, sc.events, ref);
    }
    std::vector<float> refFlat;
    for (const auto& r : ref.rows) refFlat.insert(refFlat.end(), r.begin(), r.end());
    QVERIFY2(bitEqual(std::vector<float>(first.begin(), first.begin() + 200 * static_cast<long>(kSignalCount)),
                      std::vector<float>(refFlat.begin(), refFlat.begin() + 200 * static_cast<long>(kSignalCount))),
             "the record before the snapshot differs from the model's run");
    QVERIFY(waitUntil([&] { return w->eventLog()->rowCount() == 2; }));

    // backtrack: a new run id, the record up to t1 kept, the events after t1 gone from the log
    w->instructorPanel()->snapshotList()->setCurrentRow(0);
    QTest::mouseClick(w->instructorPanel()->backtrackButton(), Qt::LeftButton);
    QVERIFY(waitUntil([&] { return w->controller().status().runId > runBefore && st.runId() > runBefore; }));
    QVERIFY(waitUntil([&] { return st.rows() == 201 && w->controller().status().simTime == 1.0; }));
    QVERIFY(bitEqual(recordRows(st, 0, 201), std::vector<float>(first.begin(), first.begin() + 201 * static_cast<long>(kSignalCount))));
    QVERIFY(waitUntil([&] { return w->eventLog()->rowCount() == 0; }));
    QCOMPARE(w->controller().params()[P::F1], sc.params[P::F1]);  // the seal-wear event is undone
    QCOMPARE(w->controller().snapshots().size(), std::size_t{1});  // t1 itself stays

    // second pass to 3 s: every sample after t1 bit-identical to the first pass
    QVERIFY(runTo(*w, 3.0));
    const std::vector<float> second = recordRows(st, 0, 601);
    QVERIFY2(bitEqual(second, first), "the run after the backtrack differs from the first pass");
    QCOMPARE(second[600 * kSignalCount + bit], bitAt3);
    QVERIFY(waitUntil([&] { return w->eventLog()->rowCount() == 2; }));
    QCOMPARE(w->controller().params()[P::active_on], 0.0);
    // the CSV export of the backtracked run = the model run with a snapshot at 1 s (whose
    // solver restart the original run had too), byte for byte
    const QString csv = dir.filePath(QStringLiteral("back.csv"));
    QSignalSpy done(w.get(), &MainWindow::csvExportFinished);
    w->exportCsv(csv);
    QVERIFY(done.wait(10000));
    QVERIFY(done.last().at(0).toBool());
    std::ostringstream want;
    {
        CsvSink sink(want);
        Simulation sim(sc.params);
        sim.setEventSchedule(EventSchedule(sc.events));
        sim.advanceTo(1.0, sink);
        (void)sim.snapshot();
        sim.advanceTo(3.0, sink);
    }
    QVERIFY2(readAll(csv).toStdString() == want.str(), "the CSV of the backtracked run differs");
}

void UiInstructorTest::exercisesMenuLoadsTheExamples() {
    auto w = makeWindow();
    QMenu* menu = w->findChild<QMenu*>(QStringLiteral("exercisesMenu"));
    QVERIFY(menu != nullptr);
    QCOMPARE(menu->actions().size(), static_cast<qsizetype>(exercises().size()));
    QVERIFY(exercises().size() >= 3);
    const Scenario& ex = exercises().front();
    const auto before = w->controller().status().runId;
    menu->actions().front()->trigger();
    QVERIFY(waitUntil([&] { return w->controller().status().runId > before && w->controller().params(0)[P::t_end] == ex.params[P::t_end]; }));
    QVERIFY(w->document().events() == ex.events);
    QCOMPARE(w->instructorPanel()->timelineTable()->rowCount(), static_cast<int>(ex.events.size()));
    QVERIFY(!ex.events.empty());
    QVERIFY(!w->document().isModified());
}

QTEST_MAIN(UiInstructorTest)
#include "ui_instructor_test.moc"
