// Configurations compared on the same sea: lanes A, B, C run in lockstep on lane A's sea;
// a lane's metrics equal a single run of the same configuration on that sea, exactly; the CSV
// export covers every lane; restarts keep the lanes aligned; the KPI panel shows the change
// against A; the frequency response overlays the lanes.
#include <QComboBox>
#include <QHeaderView>
#include <QMenu>
#include <QScrollBar>
#include <QTableWidget>
#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <memory>
#include <sstream>

#include "model/run/lanes.h"
#include "model/analysis/metrics.h"
#include "model/analysis/modal.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "ui/session/run_store.h"
#include "ui/session/sim_controller.h"
#include "ui/views/bode_panel.h"
#include "ui/views/charts/bode_chart.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/kpi_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/param_control.h"
#include "ui/views/parameter_panel.h"
#include "ui/views/plot_panel.h"
#include "cli_process.h"
#include "ui_test_util.h"

using namespace heavelab;
using namespace heavelab::ui;
using heavelab::ui::test::heavelabCliCsv;
using heavelab::ui::test::waitUntil;
using heavelab::ui::test::kDt;
using heavelab::ui::test::loadAndWait;
using heavelab::ui::test::runTo;

namespace {
std::unique_ptr<MainWindow> makeWindow() { return heavelab::ui::test::makeWindow(QSize(1600, 1000), false); }
}  // namespace

namespace {


// A3 in lane A, I1 in lane B, both applied.
bool twoLanes(MainWindow& w) {
    if (!w.loadPreset(QStringLiteral("A3"))) return false;
    if (!waitUntil([&] { return w.controller().params(0) == presetById("A3").params; })) return false;
    if (!w.addLane(QStringLiteral("I1"))) return false;
    return waitUntil([&] {
        return w.controller().laneCount() == 2 &&
               w.controller().params(1) == onTheSeaOf(presetById("I1").params, presetById("A3").params);
    });
}


MetricList singleRun(const Params& p) {
    MetricsRecorder rec(p);
    runToEnd(p, rec);
    return rec.metrics();
}

}  // namespace

class UiLanesTest : public QObject {
    Q_OBJECT
private slots:
    void lanesShareTheSeaAndEqualSingleRunsExactly();
    void csvExportCoversEveryLane();
    void restartsKeepTheLanesAligned();
    void removingALaneAndTheFrequencyResponse();
    void lanesAskedForAtOnceKeepTheirScenarios();
    void aRefusedLaneGivesItsPlaceBack();
    void aDuplicateLaneShowsNoChange();
    void threeLanesFitA1024x700Window();
};

void UiLanesTest::lanesShareTheSeaAndEqualSingleRunsExactly() {
    auto w = makeWindow();
    QVERIFY(twoLanes(*w));
    w->kpiPanel()->setMode(KpiMode::kScenarioWindow);
    QVERIFY(runTo(*w, 300.0));
    // the same sea by construction: the heave of both lanes is the same, sample by sample
    const RunStore& a = w->controller().runStore(0);
    const RunStore& b = w->controller().runStore(1);
    QCOMPARE(a.rows(), b.rows());
    for (long k = 0; k < a.rows(); k += 997) QCOMPARE(a.value(k, Sig::heave), b.value(k, Sig::heave));
    // KPIs of each lane = a single run of that configuration on that sea, exactly
    KpiPanel* kpi = w->kpiPanel();
    QVERIFY(waitUntil([&] { return !kpi->result().metrics.empty() && !kpi->result().partial; }));
    const MetricList refA = singleRun(presetById("A3").params);
    const MetricList refB = singleRun(onTheSeaOf(presetById("I1").params, presetById("A3").params));
    QCOMPARE(kpi->result().metrics, refA);
    // the panel: one column per lane plus the change against A
    const double ppA = metricValue(refA, "bit_pp_kN"), ppB = metricValue(refB, "bit_pp_kN");
    QCOMPARE(kpi->shownText("bit_pp_kN", 1), QString::number(ppA, 'f', 3) + QStringLiteral(" kN"));
    QVERIFY(waitUntil([&] { return kpi->shownText("bit_pp_kN", 2) == QString::number(ppB, 'f', 3) + QStringLiteral(" kN"); }));
    const QString diff = kpi->shownText("bit_pp_kN", 3);
    QVERIFY2(diff.startsWith(QString::number(ppB - ppA, 'f', 3)) &&
                 diff.contains(QStringLiteral("(%1 %)").arg(100.0 * (ppB - ppA) / ppA, 0, 'f', 0)),
             qPrintable(diff));
    qInfo("A3 vs I1 over [100, 300) s: bit p-p %.3f vs %.3f kN (%s)", ppA, ppB, qPrintable(diff));
    QVERIFY2(diff.contains(QStringLiteral(" kN")), qPrintable(diff));  // the change carries its unit
    // at 1600 x 1000 the dock widens so that B - A shows without scrolling
    QTableWidget* table = kpi->table();
    QVERIFY(waitUntil([&] {
        return table->horizontalScrollBar()->maximum() == 0 &&
               table->columnViewportPosition(3) + table->columnWidth(3) <= table->viewport()->width();
    }, 3000));
    // every chart overlays both lanes: line i*2 + lane
    PlotPanel* plot = w->plotPanel();
    plot->refreshNow();
    QCOMPARE(plot->laneCount(), 2);
    QVERIFY(!plot->seriesPoints(2, 0).isEmpty() && !plot->seriesPoints(2, 1).isEmpty());
}

void UiLanesTest::csvExportCoversEveryLane() {
    auto w = makeWindow();
    QVERIFY(twoLanes(*w));
    QVERIFY(runTo(*w, 20.0));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("lanes.csv"));
    QSignalSpy done(w.get(), &MainWindow::csvExportFinished);
    w->exportCsv(path);
    QVERIFY(done.wait(30000));
    QVERIFY(done.first().at(0).toBool());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const std::string got = f.readAll().toStdString();
    // expected: "lane," + the CLI's header, then each lane's rows from heavelab-cli run, prefixed
    // with its letter; lane B is I1 on A3's sea, given to the CLI as a scenario file
    Params onSea = onTheSeaOf(presetById("I1").params, presetById("A3").params);
    onSea.set(P::t_end, 20.0);
    const QString laneB = dir.filePath(QStringLiteral("laneB.json"));
    saveScenarioFile(Scenario{"laneB", "I1 on A3's sea", "", onSea}, laneB.toStdString());
    const QByteArray cliA = heavelabCliCsv(
        {QStringLiteral("--preset"), QStringLiteral("A3"), QStringLiteral("--t-end"), QStringLiteral("20")},
        dir.filePath(QStringLiteral("a.csv")));
    const QByteArray cliB = heavelabCliCsv({QStringLiteral("--scenario"), laneB}, dir.filePath(QStringLiteral("b.csv")));
    QVERIFY2(!cliA.isEmpty() && !cliB.isEmpty(), "heavelab-cli run failed");
    std::ostringstream want;
    bool header = true;
    for (const auto& [letter, csv] : {std::pair{"A", cliA.toStdString()}, std::pair{"B", cliB.toStdString()}}) {
        std::istringstream in(csv);
        std::string line;
        std::getline(in, line);
        if (header) want << "lane," << line << '\n';
        header = false;
        while (std::getline(in, line)) want << letter << ',' << line << '\n';
    }
    QVERIFY2(got == want.str(), "lane CSV = heavelab-cli rows of each lane with a lane column");
}

void UiLanesTest::restartsKeepTheLanesAligned() {
    auto w = makeWindow();
    QVERIFY(twoLanes(*w));
    QVERIFY(runTo(*w, 10.0));
    const auto run = w->controller().status().runId;
    // edit lane B's bit weight (re-balancing): every lane restarts at t = 0, lane A unchanged
    ParameterPanel* pp = w->parameterPanel();
    pp->laneBox()->setCurrentIndex(1);
    QCOMPARE(pp->control(P::W_bit)->value(), presetById("I1").params[P::W_bit]);
    pp->control(P::W_bit)->edit(70e3);
    QVERIFY(waitUntil([&] { return w->controller().params(1)[P::W_bit] == 70e3; }));
    QVERIFY(waitUntil([&] { return w->controller().status().runId > run; }));
    QCOMPARE(w->controller().params(0)[P::W_bit], presetById("A3").params[P::W_bit]);
    QVERIFY(waitUntil([&] {
        return w->controller().runStore(0).rows() == w->controller().runStore(1).rows() &&
               w->controller().runStore(0).lastTime() < 1.0;
    }));
    QVERIFY(std::abs(w->controller().runStore(1).value(0, Sig::bit_load) - 70e3) < 0.05);
    // a sea key edited in lane B is the sea of every lane
    pp->control(P::heave_amp)->edit(0.9);
    QVERIFY(waitUntil([&] {
        return w->controller().params(0)[P::heave_amp] == 0.9 && w->controller().params(1)[P::heave_amp] == 0.9;
    }));
    QVERIFY(runTo(*w, 5.0));
    const RunStore& a = w->controller().runStore(0);
    const RunStore& b = w->controller().runStore(1);
    for (long k = 0; k < a.rows(); k += 101) QCOMPARE(a.value(k, Sig::heave), b.value(k, Sig::heave));
}

void UiLanesTest::removingALaneAndTheFrequencyResponse() {
    auto w = makeWindow();
    QVERIFY(twoLanes(*w));
    QVERIFY(w->addLane(QStringLiteral("L1")));
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 3; }));
    QVERIFY(!w->addLane(QStringLiteral("A1")));  // three at most
    // the Bode view overlays the lanes: three outputs per lane
    BodePanel* bode = w->bodePanel();
    QVERIFY(waitUntil([&] { return bode->magnitudeChart()->curvePoints(8).size() == 400; }));
    // the sub (lane B) takes the 1.9 Hz content off the bit: far below lane A there
    auto at = [&](int curve, double f) {
        for (const QPointF& p : bode->magnitudeChart()->curvePoints(curve))
            if (p.x() >= f) return p.y();
        return 0.0;
    };
    QVERIFY2(at(1, 1.9) < at(0, 1.9) - 30.0, "I1's bit load at 1.9 Hz more than 30 dB below A3's");
    // every lane's natural frequencies are marked (= its modal analysis), labelled with its
    // letter on the magnitude chart; the phase chart has the lines only (its curves run along
    // the top); the legend draws each curve's dash
    for (int l = 0; l < 3; ++l) {
        std::vector<double> want;
        for (const Mode& m : calcModes(w->controller().params(l)).modes)
            if (m.freqHz > 0) want.push_back(m.freqHz);
        const auto marks = bode->magnitudeChart()->markers(l);
        QCOMPARE(marks.size(), want.size());
        QVERIFY(!want.empty());
        for (std::size_t i = 0; i < want.size(); ++i) {
            QCOMPARE(marks[i].first, want[i]);
            QVERIFY2(marks[i].second.startsWith(laneName(l) + QStringLiteral(" ")), qPrintable(marks[i].second));
            QCOMPARE(bode->phaseChart()->markers(l)[i].second, QString());
        }
    }
    QVERIFY(bode->magnitudeChart()->legendDrawsLines() && bode->phaseChart()->legendDrawsLines());
    // the Lanes menu, full: no greyed-out "lane D" entries; Remove B and C have their own letters
    auto* lanes = w->findChild<QMenu*>(QStringLiteral("lanesMenu"));
    QVERIFY(lanes != nullptr);
    emit lanes->aboutToShow();
    QStringList removeKeys;
    for (const QAction* a : lanes->actions()) {
        QVERIFY2(!a->text().contains(QStringLiteral("lane D")), qPrintable(a->text()));
        if (a->text().startsWith(QStringLiteral("Remove"))) removeKeys << a->text().section(QLatin1Char('&'), 1).left(1);
    }
    QCOMPARE(removeKeys, (QStringList{QStringLiteral("B"), QStringLiteral("C")}));
    w->removeLane(1);
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 2; }));
    // C moved up to B: lane B is now L1
    QVERIFY(waitUntil([&] {
        return w->controller().params(1) == onTheSeaOf(presetById("L1").params, presetById("A3").params);
    }));
    QCOMPARE(w->plotPanel()->laneCount(), 2);
    w->removeLane(1);
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 1 && w->plotPanel()->laneCount() == 1; }));
}

void UiLanesTest::lanesAskedForAtOnceKeepTheirScenarios() {
    // heavelab --compare I1 --compare A1: both lanes are asked for before the worker's first
    // status says lane B runs; each keeps its own scenario (titles, report, saved lane)
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(w->addLane(QStringLiteral("I1")));
    QVERIFY(w->addLane(QStringLiteral("A1")));
    QVERIFY(!w->addLane(QStringLiteral("A2")));  // A, B, C asked for: no fourth
    QVERIFY2(w->lastError().contains(QStringLiteral("At most 3 lanes")), qPrintable(w->lastError()));
    const Params a3 = presetById("A3").params;
    QVERIFY(waitUntil([&] {
        return w->controller().laneCount() == 3 && w->controller().params(1) == onTheSeaOf(presetById("I1").params, a3) &&
               w->controller().params(2) == onTheSeaOf(presetById("A1").params, a3);
    }));
    QCOMPARE(QString::fromStdString(w->laneScenario(1).id), QStringLiteral("I1"));
    QCOMPARE(QString::fromStdString(w->laneScenario(2).id), QStringLiteral("A1"));
    QCOMPARE(w->kpiPanel()->lanes(), 3);
    // removing B moves C's scenario down with its run
    w->removeLane(1);
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 2; }));
    QCOMPARE(QString::fromStdString(w->laneScenario(1).id), QStringLiteral("A1"));
    QVERIFY(w->addLane(QStringLiteral("I1")));
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 3; }));
    QCOMPARE(QString::fromStdString(w->laneScenario(2).id), QStringLiteral("I1"));
}

void UiLanesTest::aRefusedLaneGivesItsPlaceBack() {
    // a lane whose string cannot be balanced is refused by the worker; the lane asked for right
    // after it becomes lane B, with its own scenario
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    Scenario bad = presetById("I1");
    bad.id = "unbalanced";
    bad.params.set(P::W_bit, 900e3);  // more than the buoyed weight of the lower string
    QVERIFY(w->addLaneScenario(bad));
    QVERIFY(w->addLane(QStringLiteral("A1")));
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 2 && w->lastError().contains(QStringLiteral("not added")); }));
    QCOMPARE(QString::fromStdString(w->laneScenario(1).id), QStringLiteral("A1"));
    QCOMPARE(w->controller().params(1), onTheSeaOf(presetById("A1").params, presetById("A3").params));
    QVERIFY(w->addLane(QStringLiteral("I1")));
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 3; }));
    QCOMPARE(QString::fromStdString(w->laneScenario(2).id), QStringLiteral("I1"));
}

// Lane B = a copy of lane A: the same numbers, so every change against A reads "0", never
// "+0.000" or "(+0 %)" / "(-0 %)".
void UiLanesTest::aDuplicateLaneShowsNoChange() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    w->duplicateLaneA();
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 2; }));
    QVERIFY(runTo(*w, 30.0));
    KpiPanel* kpi = w->kpiPanel();
    const char* names[] = {"bit_mean_kN", "bit_pp_kN", "bit_std_kN", "liftoffs", "off_bottom_frac", "rope_pp_kN", "stroke_pp_m"};
    QVERIFY(waitUntil([&] {
        for (const char* n : names)
            if (kpi->shownText(n, 2) == QStringLiteral("\u2013") || kpi->shownText(n, 2) != kpi->shownText(n, 1)) return false;
        return true;
    }));
    for (const char* n : names) QCOMPARE(kpi->shownText(n, 3), QStringLiteral("0"));
}

// At 1024 x 700 with three lanes every KPI column shows without scrolling (the dock takes at
// most 40 % of the window: the units move to the KPI names, the change's % under it), and no
// chart's legend runs onto its plot.
void UiLanesTest::threeLanesFitA1024x700Window() {
    auto w = heavelab::ui::test::makeWindow(QSize(1024, 700), false);
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(w->addLane(QStringLiteral("I1")));
    QVERIFY(w->addLane(QStringLiteral("A1")));
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 3; }));
    QVERIFY(runTo(*w, 30.0));
    KpiPanel* kpi = w->kpiPanel();
    QVERIFY(waitUntil([&] { return kpi->shownText("bit_pp_kN", 5) != QStringLiteral("\u2013"); }));
    QVERIFY(kpi->compact());
    QCOMPARE(kpi->table()->item(1, 0)->text(), QStringLiteral("Bit load peak-to-peak [kN]"));
    QVERIFY2(kpi->shownText("bit_pp_kN", 3).contains(QLatin1Char('\n')), qPrintable(kpi->shownText("bit_pp_kN", 3)));
    QTableWidget* table = kpi->table();
    const int last = table->columnCount() - 1;
    QCOMPARE(last, 5);
    QVERIFY2(waitUntil([&] {
                 return table->horizontalScrollBar()->maximum() == 0 &&
                        table->columnViewportPosition(last) + table->columnWidth(last) <= table->viewport()->width();
             }, 3000),
             qPrintable(QStringLiteral("table %1 px in a %2 px viewport")
                            .arg(table->columnViewportPosition(last) + table->columnWidth(last))
                            .arg(table->viewport()->width())));
    PlotPanel* plot = w->plotPanel();
    plot->refreshNow();
    for (int i = 0; i < plot->chartCount(); ++i) {
        const ChartWidget* c = plot->chart(i);
        QVERIFY2(c->legendBottom() <= c->plotArea().top(),
                 qPrintable(QStringLiteral("chart %1: legend to y = %2, plot from y = %3").arg(i).arg(c->legendBottom()).arg(c->plotArea().top())));
    }
}

QTEST_MAIN(UiLanesTest)
#include "ui_lanes_test.moc"
