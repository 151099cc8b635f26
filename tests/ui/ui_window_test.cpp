// End-to-end tests of the HeaveLab window (offscreen): parameter edits reach the model and
// change its output, run control, exports (PNG/SVG/PDF/CSV), the exported CSV equals
// heavelab-cli's, the KPI panel equals computeMetrics on the same window, bad files, refused
// edits and solver failures give messages rather than crashes, and closing while the model runs
// at full speed is quick.
#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QRegularExpression>
#include <QScreen>
#include <QSignalSpy>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include <cmath>
#include <memory>

#include "model/physics/feedforward.h"
#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "ui/session/run_store.h"
#include "ui/session/sim_controller.h"
#include "ui/views/display_units.h"
#include "ui/views/kpi_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/param_control.h"
#include "ui/views/parameter_panel.h"
#include "ui/views/plot_panel.h"
#include "ui/views/study/operability_view.h"
#include "ui/views/window/file_menu.h"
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
std::unique_ptr<MainWindow> makeWindow() { return heavelab::ui::test::makeWindow(); }
}  // namespace

namespace {




QList<QMessageBox*> openBoxes(MainWindow& w) {
    QList<QMessageBox*> boxes;
    for (QMessageBox* b : w.findChildren<QMessageBox*>())
        if (b->isVisible()) boxes << b;
    return boxes;
}

void closeBoxes(MainWindow& w) {
    for (QMessageBox* b : openBoxes(w)) b->close();
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class UiWindowTest : public QObject {
    Q_OBJECT
private slots:
    // settings go to XDG_CONFIG_HOME (set by ctest to the build tree) under a test-only name
    void initTestCase() { QCoreApplication::setOrganizationName(QStringLiteral("HeaveLabTest")); }
    void controlsAndChartsCarryUnits();
    void sliderEditReachesTheModelAndChangesTheOutput();
    void rebalancingEditRestartsAndShowsQuickly();
    void continuedEditShowsInTheChartWithin100ms();
    void refusedEditRevertsTheControl();
    void startPauseStepReset();
    void exportsProduceValidFiles();
    void exportFailureGivesAMessage();
    void csvOfA3Run60sEqualsHeavelabCli();
    void kpiPanelEqualsComputeMetricsOnTheSameWindow();
    void corruptScenarioGivesErrorTextNotCrash();
    void scenarioSaveOpenRoundTrip();
    void solverFailurePausesAndKeepsTheData();
    void retuneFeedForwardSetsDesignGains();
    void cursorReadsExactValuesAndZoomLeavesFollow();
    void settingsRememberRecentFilesAndLayout();
    void firstStartFitsTheScreen();
    void closingWhileRunningFullSpeedIsQuick();
    void fileMenuHoldsTheSessionEntriesAboveQuit();
    void typedValuesOutOfRangeAreRefusedWithTheRange();
    void quitAsksAboutUnsavedEdits();
    void aSavedGeometryLargerThanTheScreenIsFitted();
    void aLongMessageNeverWidensTheWindow();
    void chartExportsFollowTheExtension();
};

void UiWindowTest::controlsAndChartsCarryUnits() {
    auto w = makeWindow();
    ParameterPanel* pp = w->parameterPanel();
    struct Expect { P id; const char* unit; };
    for (const Expect& e : {Expect{P::D_sea, "[m]"}, Expect{P::D_drill, "[m]"}, Expect{P::k6, "[kN/m]"},
                            Expect{P::W_bit, "[kN]"}, Expect{P::F_pre, "[kN]"}, Expect{P::heave_T, "[s]"},
                            Expect{P::m_bs, "[kg]"}, Expect{P::Hs, "[m]"}}) {
        ParamControl* c = pp->control(e.id);
        QVERIFY(c != nullptr);
        QVERIFY2(c->labelText().contains(QString::fromLatin1(e.unit)), qPrintable(c->labelText()));
        QVERIFY(c->labelText().contains(qstr(paramSpec(e.id).label)));
        QVERIFY(c->toolTipText().contains(qstr(paramSpec(e.id).doc).toHtmlEscaped().left(30)));
    }
    // every model switch has a control
    for (P id : {P::active_on, P::sub_on, P::k_bs, P::F_bs, P::m_bs, P::heave_amp, P::heave_type,
                 P::gamma, P::seed, P::Tp, P::tau_d, P::linear_seal})
        QVERIFY(pp->control(id) != nullptr);
    // chart axes: titles with units
    PlotPanel* plot = w->plotPanel();
    QVERIFY(plot->axisTitle(0, 0).contains(QStringLiteral("[mm]")));  // motion about static
    QVERIFY(plot->axisTitle(1, 0).contains(QStringLiteral("[m]")));
    QVERIFY(plot->axisTitle(1, 1).contains(QStringLiteral("[kN]")));
    QVERIFY(plot->axisTitle(2, 0).contains(QStringLiteral("[kN]")));
    QVERIFY(plot->axisTitle(3, 0).contains(QStringLiteral("[kN]")));
    QVERIFY(plot->axisTitle(3, 2).contains(QStringLiteral("[s]")));
    // presets menu: every preset with its description
    QMenu* presetsMenu = nullptr;
    for (QAction* a : w->menuBar()->actions())
        if (a->text().contains(QStringLiteral("Presets"))) presetsMenu = a->menu();
    QVERIFY(presetsMenu != nullptr);
    QCOMPARE(presetsMenu->actions().size(), static_cast<qsizetype>(presets().size()));
    for (QAction* a : presetsMenu->actions()) QVERIFY(!a->toolTip().isEmpty() && a->toolTip() != a->text());
}

void UiWindowTest::sliderEditReachesTheModelAndChangesTheOutput() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    ParamControl* amp = w->parameterPanel()->control(P::heave_amp);
    QSignalSpy applied(&w->controller(), &SimController::paramsApplied);
    amp->slider()->setValue(0);  // as a user drags it to the left end
    QCOMPARE(amp->value(), 0.0);
    QVERIFY(waitUntil([&] { return w->controller().params()[P::heave_amp] == 0.0; }, 2000));
    QVERIFY(!applied.isEmpty());
    QVERIFY(applied.last().at(0).value<ParamsReport>().effect == EditEffect::kContinued);

    QVERIFY(runTo(*w, 40.0));
    // the sea cross-fades to calm over one period: no heave left after it
    const RunStore& h = w->controller().runStore();
    double maxHeave = 0;
    for (long i = h.lowerBound(20.0); i < h.rows(); ++i)
        maxHeave = std::max(maxHeave, std::abs(static_cast<double>(h.value(i, Sig::heave))));
    // (x1 is integrated from the heave acceleration: only solver-tolerance residue remains)
    QVERIFY2(maxHeave < 1e-5, qPrintable(QString::number(maxHeave)));
}

void UiWindowTest::rebalancingEditRestartsAndShowsQuickly() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    w->setSpeed(1.0);
    w->start();
    QVERIFY(waitUntil([&] { return w->controller().status().simTime > 0.5; }));
    const RunStore& h = w->controller().runStore();
    QElapsedTimer clock;
    clock.start();
    w->parameterPanel()->control(P::W_bit)->spinBox()->setValue(80.0);  // kN
    QVERIFY(waitUntil([&] {
        return !h.empty() && h.firstRow() == 0 && std::abs(h.value(0, Sig::bit_load) - 80e3) < 0.05;
    }, 2000));
    const qint64 buffered = clock.elapsed();
    // ... and on the bit-load chart (chart 2, line 0, kN): its line now starts at (0, 80 kN)
    QVERIFY(waitUntil([&] {
        const QList<QPointF> pts = w->plotPanel()->seriesPoints(2, 0);
        return !pts.isEmpty() && pts.first().x() == 0.0 && std::abs(pts.first().y() - 80.0) < 1e-6;
    }, 2000));
    const qint64 shown = clock.elapsed();
    qInfo("re-balancing edit at 1x: new equilibrium in the chart buffer after %lld ms, in the "
          "chart series after %lld ms", buffered, shown);
    QVERIFY(shown < 100);
    QVERIFY(waitUntil([&] { return w->statusBar()->currentMessage().contains(QStringLiteral("re-balanced")); }, 2000));
    QVERIFY(w->controller().status().state == RunState::kRunning);  // still running, from t = 0
    QCOMPARE(w->controller().params()[P::W_bit], 80e3);
}

void UiWindowTest::continuedEditShowsInTheChartWithin100ms() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    w->setSpeed(1.0);
    w->start();
    QVERIFY(waitUntil([&] { return w->controller().status().simTime > 2.0; }));
    const double tEdit = w->controller().status().simTime;
    QElapsedTimer clock;
    clock.start();
    w->parameterPanel()->control(P::active_on)->checkBox()->setChecked(false);  // passive
    // the actuator-force line (chart 1, line 2) ends in a zero drawn after the edit
    QVERIFY(waitUntil([&] {
        const QList<QPointF> pts = w->plotPanel()->seriesPoints(1, 2);
        return !pts.isEmpty() && pts.last().x() > tEdit && pts.last().y() == 0.0;
    }, 2000));
    const qint64 shown = clock.elapsed();
    qInfo("continued edit (active -> passive) at 1x: visible in the chart after %lld ms", shown);
    QVERIFY(shown < 100);
    QVERIFY(w->controller().params()[P::active_on] == 0.0);
}

void UiWindowTest::refusedEditRevertsTheControl() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    ParamControl* wb = w->parameterPanel()->control(P::W_bit);
    wb->edit(900e3);  // more than the buoyed weight of the lower string: cannot be balanced
    QVERIFY(waitUntil([&] { return !w->lastError().isEmpty(); }, 2000));
    QVERIFY2(w->lastError().contains(QStringLiteral("W_bit")) || w->lastError().contains(QStringLiteral("T4")),
             qPrintable(w->lastError()));
    QVERIFY(waitUntil([&] { return wb->value() == 60e3; }, 2000));
    QCOMPARE(w->controller().params()[P::W_bit], 60e3);
    QVERIFY(!openBoxes(*w).isEmpty());
    closeBoxes(*w);
}

void UiWindowTest::startPauseStepReset() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    const RunStatus& st = w->controller().status();
    w->setSpeed(10.0);
    w->start();
    QVERIFY(waitUntil([&] { return st.state == RunState::kRunning && st.simTime > 1.0; }));
    w->pause();
    QVERIFY(waitUntil([&] { return st.state == RunState::kPaused; }));
    const double t1 = st.simTime;
    QTest::qWait(200);
    QCOMPARE(st.simTime, t1);
    QVERIFY(waitUntil([&] { return w->controller().runStore().lastTime() == t1; }));

    w->step();
    QVERIFY(waitUntil([&] { return st.simTime > t1; }));
    QVERIFY(std::abs(st.simTime - (t1 + 0.1)) < 0.5 * kDt);
    QVERIFY(st.state == RunState::kPaused);

    w->reset();
    QVERIFY(waitUntil([&] { return st.simTime == 0.0 && w->controller().runStore().rows() == 1; }));
    QVERIFY(st.state == RunState::kPaused);  // a paused run stays paused at Reset
    // and it runs again after the reset
    w->start();
    QVERIFY(waitUntil([&] { return st.simTime > 0.5; }));
}

void UiWindowTest::exportsProduceValidFiles() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 20.0));
    QTemporaryDir dir;
    const QSize size = w->plotPanel()->chartsSize();
    QVERIFY(size.width() > 400 && size.height() > 400);

    const QString png = dir.filePath(QStringLiteral("charts.png"));
    QVERIFY(w->exportChartsPng(png));
    const QImage img(png);
    QVERIFY(!img.isNull());
    QCOMPARE(img.size(), size * 2);  // twice the screen resolution
    int inked = 0;
    for (int y = 0; y < img.height(); y += 4)
        for (int x = 0; x < img.width(); x += 4)
            if (qGray(img.pixel(x, y)) < 200) ++inked;
    QVERIFY2(inked > img.width() * img.height() / 16 / 100, "the PNG is blank");

    const QString svg = dir.filePath(QStringLiteral("charts.svg"));
    QVERIFY(w->exportChartsSvg(svg));
    QSvgRenderer renderer(svg);
    QVERIFY(renderer.isValid());
    QCOMPARE(renderer.viewBox(), QRect(QPoint(0, 0), size));
    QVERIFY(readAll(svg).contains("<path"));

    const QString pdf = dir.filePath(QStringLiteral("charts.pdf"));
    QVERIFY(w->exportChartsPdf(pdf));
    const QByteArray pdfBytes = readAll(pdf);
    QVERIFY(pdfBytes.startsWith("%PDF-"));
    QVERIFY(pdfBytes.contains("%%EOF"));
    QCOMPARE(static_cast<int>(pdfBytes.count("/Type /Page\n") + pdfBytes.count("/Type /Page ") +
                              pdfBytes.count("/Type /Page/") + pdfBytes.count("/Type /Page>")) >= 1,
             true);

    const QString csv = dir.filePath(QStringLiteral("run.csv"));
    QSignalSpy done(w.get(), &MainWindow::csvExportFinished);
    w->exportCsv(csv);
    QVERIFY(done.wait(10000));
    QCOMPARE(done.last().at(0).toBool(), true);
    const QList<QByteArray> lines = readAll(csv).trimmed().split('\n');
    // the file format's header (docs: the CSV columns), written out here, not taken from the writer
    const QByteArray header =
        "t [s],heave_x1 [m],comp_x7 [m],block_x9 [m],upper_x11 [m],lower_x13 [m],bit_pos [m],"
        "stroke [m],bit_load [kN],rope_load [kN],act_force [kN],hook_load_T3 [kN],lower_T4 [kN],"
        "air_pressure [MPa],sub_z [m],sub_force [kN]";
    QCOMPARE(lines.first(), header);
    QCOMPARE(lines.size() - 1, static_cast<qsizetype>(20.0 / kDt) + 1);  // t = 0 ... 20 s
    for (qsizetype i = 1; i < lines.size(); i += 997) {
        const QList<QByteArray> cells = lines[i].split(',');
        QCOMPARE(cells.size(), header.count(',') + 1);
        QVERIFY(std::abs(cells[0].toDouble() - static_cast<double>(i - 1) * kDt) < 1e-9);
    }
}

void UiWindowTest::exportFailureGivesAMessage() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    QVERIFY(!w->exportChartsPng(QStringLiteral("/nonexistent-dir/x/charts.png")));
    QVERIFY(w->lastError().contains(QStringLiteral("charts.png")));
    QVERIFY(!openBoxes(*w).isEmpty());
    closeBoxes(*w);
    QSignalSpy done(w.get(), &MainWindow::csvExportFinished);
    w->exportCsv(QStringLiteral("/nonexistent-dir/x/run.csv"));
    QVERIFY(done.wait(10000));
    QCOMPARE(done.last().at(0).toBool(), false);
    QVERIFY(w->lastError().contains(QStringLiteral("run.csv")));
    closeBoxes(*w);
}

void UiWindowTest::csvOfA3Run60sEqualsHeavelabCli() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 60.0));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("ui.csv"));
    QSignalSpy done(w.get(), &MainWindow::csvExportFinished);
    w->exportCsv(path);
    QVERIFY(done.wait(10000));
    QVERIFY(done.last().at(0).toBool());
    const QByteArray ui = readAll(path);
    QCOMPARE(ui.count('\n'), qsizetype{1 + 12001});
    // the real CLI binary: byte for byte
    const QByteArray cli =
        heavelabCliCsv({QStringLiteral("--preset"), QStringLiteral("A3"), QStringLiteral("--t-end"),
                        QStringLiteral("60")},
                       dir.filePath(QStringLiteral("cli.csv")));
    QVERIFY2(!cli.isEmpty(), "heavelab-cli run failed");
    QVERIFY2(cli == ui, "UI CSV differs from heavelab-cli's");
}

void UiWindowTest::kpiPanelEqualsComputeMetricsOnTheSameWindow() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    w->kpiPanel()->setPeriods(3);
    QVERIFY(runTo(*w, 45.0));
    QVERIFY(waitUntil([&] {
        const KpiResult& r = w->kpiPanel()->result();
        return r.runId == w->controller().status().runId && r.k1 == 9001 && r.periods == 3.0;
    }));
    const KpiResult r = w->kpiPanel()->result();
    QCOMPARE(r.k1 - r.k0, 6000L);  // 3 periods of 10 s at 200 Hz
    QVERIFY(!r.partial);

    // the same samples from an independent model run
    struct Collect : SampleSink {
        long k0, k1, k = 0;
        std::vector<MetricSample> window;
        void onSample(const Sample& s) override {
            if (k >= k0 && k < k1) window.push_back(toMetricSample(s.s));
            ++k;
        }
    } sink;
    sink.k0 = r.k0;
    sink.k1 = r.k1;
    Params p = presetById("A3").params;
    p.set(P::t_end, 45.0);
    runToEnd(p, sink);
    const MetricList ref = computeMetrics(sink.window, p[P::dt_out], p[P::f_hf], false);
    QCOMPARE(r.metrics.size(), ref.size());
    for (std::size_t i = 0; i < ref.size(); ++i) {
        QCOMPARE(QString::fromStdString(r.metrics[i].first), QString::fromStdString(ref[i].first));
        QCOMPARE(r.metrics[i].second, ref[i].second);
    }
    QCOMPARE(w->kpiPanel()->shownText("bit_pp_kN"),
             QString::number(metricValue(ref, "bit_pp_kN"), 'f', 3) + QStringLiteral(" kN"));
    QCOMPARE(w->kpiPanel()->shownText("rope_hf_rms_kN"),
             QString::number(metricValue(ref, "rope_hf_rms_kN"), 'f', 3) + QStringLiteral(" kN"));
}

void UiWindowTest::corruptScenarioGivesErrorTextNotCrash() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    QTemporaryDir dir;
    auto write = [&](const char* name, const QByteArray& text) {
        const QString p = dir.filePath(QString::fromLatin1(name));
        QFile f(p);
        f.open(QIODevice::WriteOnly);
        f.write(text);
        return p;
    };
    const QString broken = write("broken.json", "{ \"schema_version\": 1, \"model\": { \"D_sea\": ");
    QVERIFY(!w->openScenario(broken));
    QVERIFY(w->lastError().contains(QStringLiteral("broken.json")));
    QList<QMessageBox*> boxes = openBoxes(*w);
    QCOMPARE(boxes.size(), 1);
    // one line saying what and where, the file named once, without the JSON library's tag
    const QString said = boxes.first()->text();
    QVERIFY2(said.contains(QStringLiteral("broken.json: line 1, column ")), qPrintable(said));
    QVERIFY2(said.endsWith(QStringLiteral("expected a value, found the end of the file")), qPrintable(said));
    QCOMPARE(said.count(QStringLiteral("broken.json")), 1);
    QVERIFY(!said.contains(QLatin1Char('\n')) && !said.contains(QStringLiteral("json.exception")));
    closeBoxes(*w);

    const QString range = write("range.json", "{ \"schema_version\": 1, \"model\": { \"D_sea\": 99999 } }");
    QVERIFY(!w->openScenario(range));
    QVERIFY2(w->lastError().contains(QStringLiteral("D_sea")), qPrintable(w->lastError()));
    closeBoxes(*w);

    QVERIFY(!w->openScenario(dir.filePath(QStringLiteral("missing.json"))));
    QVERIFY(w->lastError().contains(QStringLiteral("missing.json")));
    closeBoxes(*w);

    // the window is unharmed: the old scenario still runs
    QVERIFY(w->controller().params() == presetById("A1").params);
    w->setSpeed(10.0);
    w->start();
    QVERIFY(waitUntil([&] { return w->controller().status().simTime > 0.5; }));
}

void UiWindowTest::scenarioSaveOpenRoundTrip() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    w->parameterPanel()->formationButton(2)->click();  // very hard
    w->parameterPanel()->control(P::D_sea)->edit(800.0);
    QVERIFY(waitUntil([&] {
        return w->controller().params()[P::k6] == ParameterPanel::kVeryHardK6 &&
               w->controller().params()[P::D_sea] == 800.0;
    }));
    const Params saved = w->controller().params();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("mine.json"));
    QVERIFY(w->saveScenario(path));
    QVERIFY(loadAndWait(*w, "A2"));
    QVERIFY(w->openScenario(path));
    QVERIFY(waitUntil([&] { return w->controller().params() == saved; }));
    QVERIFY(w->recentFiles().contains(QFileInfo(path).absoluteFilePath()));
    QCOMPARE(w->parameterPanel()->control(P::D_sea)->value(), 800.0);
    QVERIFY(parseScenario(readAll(path).toStdString()).params == saved);
}

void UiWindowTest::solverFailurePausesAndKeepsTheData() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    // a real solver failure: 100 000 steps of at most 1 us cannot cover one 1 s output
    // interval, so CVODE gives up (CV_TOO_MUCH_WORK) at t = 0.1 s
    Params bad = presetById("A1").params;
    bad.set(P::max_step, 1e-6);
    bad.set(P::dt_out, 1.0);
    QSignalSpy failed(&w->controller(), &SimController::runFailed);
    w->controller().loadParams(bad);
    QVERIFY(waitUntil([&] { return w->controller().params() == bad; }));
    w->setSpeed(kAsFastAsPossible);
    w->start();
    QVERIFY(failed.wait(10000));
    const RunStatus& st = w->controller().status();
    QVERIFY(waitUntil([&] { return st.state == RunState::kFailed; }));
    QVERIFY2(w->lastError().contains(QStringLiteral("CV_TOO_MUCH_WORK")), qPrintable(w->lastError()));
    QVERIFY2(w->lastError().contains(QStringLiteral("t = 0.1")), qPrintable(w->lastError()));
    QVERIFY(!openBoxes(*w).isEmpty());
    // the last good data (the t = 0 sample) stays on screen
    QVERIFY(waitUntil([&] { return w->controller().runStore().lastTime() == 0.0; }));
    closeBoxes(*w);
    // start is refused until reset; a working scenario brings back a working run
    w->start();
    QVERIFY(waitUntil([&] { return openBoxes(*w).size() == 1; }, 2000));
    closeBoxes(*w);
    QVERIFY(st.state == RunState::kFailed);
    QVERIFY(loadAndWait(*w, "A1"));
    QVERIFY(waitUntil([&] { return st.state == RunState::kPaused && st.simTime == 0.0; }));
    w->start();
    QVERIFY(waitUntil([&] { return st.simTime > 1.0; }));
}

void UiWindowTest::retuneFeedForwardSetsDesignGains() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    ParameterPanel* pp = w->parameterPanel();
    pp->control(P::tau_d)->edit(0.09);
    pp->retuneButton()->click();
    Params expect = presetById("A1").params;
    expect.set(P::tau_d, 0.09);
    const FeedForwardGains g = designFeedForward(expect);
    QVERIFY(waitUntil([&] {
        return w->controller().params()[P::ks2] == g.ks2 && w->controller().params()[P::ks3] == g.ks3;
    }));
    QVERIFY(g.ks3 > presetById("A1").params[P::ks3]);  // more delay, more phase lead
    // delay off: tau_d = 0 reaches the model
    pp->delayCheck()->setChecked(false);
    QVERIFY(waitUntil([&] { return w->controller().params()[P::tau_d] == 0.0; }));
}

void UiWindowTest::cursorReadsExactValuesAndZoomLeavesFollow() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 30.0));
    PlotPanel* plot = w->plotPanel();
    plot->refreshNow();
    QVERIFY(plot->pointCount() > 200);
    QVERIFY(plot->followLive());
    plot->zoom(0.1, 25.0);
    QVERIFY(!plot->followLive());
    QVERIFY(plot->viewStart() < 25.0 && plot->viewEnd() > 25.0);
    QVERIFY(plot->viewEnd() - plot->viewStart() < 6.5);
    plot->setCursorTime(25.0012);
    const RunStore& store = w->controller().runStore();
    const long k = store.nearest(25.0012);
    QCOMPARE(store.time(k), 25.0);
    QVERIFY2(plot->cursorText().contains(QStringLiteral("t = 25.000 s")), qPrintable(plot->cursorText()));
    QVERIFY(plot->cursorText().contains(
        QStringLiteral("F_c %1 kN").arg(static_cast<double>(store.value(k, Sig::bit_load)) * 1e-3, 0, 'f', 2)));
    plot->setFollowLive(true);
    QVERIFY(plot->followLive());
    QCOMPARE(plot->viewEnd(), 60.0);  // the 60 s window, run shorter than it
}

void UiWindowTest::settingsRememberRecentFilesAndLayout() {
    QSettings().clear();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("remembered.json"));
    MainWindow::Options o;  // useSettings = true
    QSize saved;
    {
        MainWindow w(o);
        w.resize(760, 700);  // inside the offscreen screen (800 x 800): remembered as it is
        w.show();
        saved = w.size();
        QVERIFY(waitUntil([&] { return w.controller().status().runId > 0; }));
        QVERIFY(w.saveScenario(path));
        w.findChild<QDockWidget*>(QStringLiteral("kpiDock"))->hide();
        w.kpiPanel()->setPeriods(7);
        w.close();
    }
    MainWindow again(o);
    again.show();
    QVERIFY(again.recentFiles().contains(QFileInfo(path).absoluteFilePath()));
    QCOMPARE(again.size(), saved);
    QVERIFY(!again.findChild<QDockWidget*>(QStringLiteral("kpiDock"))->isVisible());
    QCOMPARE(again.kpiPanel()->periods(), 7);
    again.close();
    QSettings().clear();
}

// A new user's first start (nothing remembered) on a screen smaller than the default 1600 x 1000
// (the offscreen platform's screen is 800 x 800): the window, docks included, is on the screen.
void UiWindowTest::firstStartFitsTheScreen() {
    QSettings().clear();
    MainWindow w{MainWindow::Options{}};
    w.show();
    const QRect avail = w.screen()->availableGeometry();
    QVERIFY2(avail.width() < 1600 && avail.height() < 1000, "the test needs a screen below 1600 x 1000");
    // no larger than the screen, except where the window's minimum size (laid out for 1024 x 700)
    // forbids it; without the fit it would be 1600 x 1000
    const QSize least = w.minimumSizeHint();
    QVERIFY2(w.width() <= std::max(avail.width(), least.width()) && w.height() <= avail.height(),
             qPrintable(QStringLiteral("%1 x %2 on %3 x %4").arg(w.width()).arg(w.height()).arg(avail.width()).arg(avail.height())));
    QVERIFY(w.geometry().top() >= avail.top() && w.geometry().left() >= avail.left());
    for (const char* dock : {"parametersDock", "kpiDock"}) {
        auto* d = w.findChild<QDockWidget*>(QString::fromLatin1(dock));
        QVERIFY2(d != nullptr, dock);
        if (d->isVisible()) QVERIFY2(w.rect().contains(d->geometry()), dock);
    }
    w.close();
    QSettings().clear();
}

void UiWindowTest::closingWhileRunningFullSpeedIsQuick() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    w->setSpeed(kAsFastAsPossible);
    w->start();
    QVERIFY(waitUntil([&] { return w->controller().status().simTime > 20.0; }));
    QTest::qWait(300);
    QVERIFY(w->controller().isRunning());
    QElapsedTimer clock;
    clock.start();
    w->close();
    w.reset();
    const qint64 ms = clock.elapsed();
    qInfo("close + destroy while running as fast as possible: %lld ms", ms);
    QVERIFY(ms < 2000);
}

void UiWindowTest::fileMenuHoldsTheSessionEntriesAboveQuit() {
    // the File menu is findable by its object name in the menu bar (the first menu there), and
    // the training station's entries are in it, above Quit
    auto w = makeWindow();
    auto* file = w->menuBar()->findChild<QMenu*>(QStringLiteral("fileMenu"));
    QVERIFY(file != nullptr);
    QCOMPARE(static_cast<QMenu*>(w->fileMenu()), file);
    QCOMPARE(w->menuBar()->actions().value(0)->menu(), file);
    QStringList texts;
    for (QAction* a : file->actions()) texts << (a->isSeparator() ? QStringLiteral("|") : a->text());
    const QStringList tail{QStringLiteral("&Report\u2026"), QStringLiteral("|"), QStringLiteral("Save sess&ion\u2026"),
                           QStringLiteral("Open sessio&n\u2026"), QStringLiteral("Co&mpare sessions\u2026"),
                           QStringLiteral("&Debrief\u2026"), QStringLiteral("|"),
                           QStringLiteral("&Quit")};
    QCOMPARE(texts.mid(texts.size() - tail.size()), tail);
    // each entry exactly once, with its shortcut
    QCOMPARE(texts.count(QStringLiteral("Save sess&ion\u2026")), 1);
    const QAction* save = file->actions()[static_cast<int>(texts.indexOf(QStringLiteral("Save sess&ion\u2026")))];
    QCOMPARE(save->shortcut(), QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
}


// Typed values outside the table's allowed range: refused, the old value kept, the allowed range
// said under the box, nothing sent (no restart). Qt's own range used to drop the keys that left
// it: 99999 became 999 m, -5 became 5 kN, and the run restarted with them.
void UiWindowTest::typedValuesOutOfRangeAreRefusedWithTheRange() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A1"));
    const auto runId = w->controller().status().runId;
    struct Case { P id; const char* typed; const char* refused; const char* allowed; };
    for (const Case& c : {Case{P::D_sea, "99999", "99999 m", "50 to 3000 m"},
                          Case{P::W_bit, "-5", "-5 kN", "1 to 1000 kN"},
                          Case{P::W_bit, "9000", "9000 kN", "1 to 1000 kN"}}) {
        ParamControl* pc = w->parameterPanel()->control(c.id);
        const double before = pc->value();
        QSignalSpy edited(pc, &ParamControl::edited);
        QDoubleSpinBox* box = pc->spinBox();
        box->setFocus();
        box->selectAll();
        QTest::keyClicks(box, QString::fromLatin1(c.typed));
        QTest::keyClick(box, Qt::Key_Return);
        QCOMPARE(edited.count(), 0);
        QCOMPARE(pc->value(), before);
        QCOMPARE(box->value(), displayUnit(c.id).toShown(before));  // the box shows the old value again
        QVERIFY2(pc->refusedText().contains(QString::fromLatin1(c.refused)) &&
                     pc->refusedText().contains(QString::fromLatin1(c.allowed)),
                 qPrintable(pc->refusedText()));
        QCOMPARE(w->controller().params(0)[c.id], before);
    }
    // an allowed value beyond the slider's span is taken as typed and clears the refusal
    ParamControl* depth = w->parameterPanel()->control(P::D_sea);
    QDoubleSpinBox* box = depth->spinBox();
    box->selectAll();
    QTest::keyClicks(box, QStringLiteral("2500"));
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(depth->value(), 2500.0);
    QVERIFY(depth->refusedText().isEmpty());
    QVERIFY(waitUntil([&] { return w->controller().params(0)[P::D_sea] == 2500.0; }));
    QVERIFY(w->controller().status().runId > runId);  // that one re-balances and restarts
}

namespace {

// Presses `button` in the unsaved-changes box once it is up (it runs its own event loop).
void answerUnsavedBox(QMessageBox::StandardButton button, bool* seen) {
    QTimer::singleShot(0, [button, seen] {
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        if (box == nullptr || box->objectName() != QLatin1String("unsavedChangesBox")) return;
        *seen = box->button(QMessageBox::Save) != nullptr && box->button(QMessageBox::Discard) != nullptr &&
                box->button(QMessageBox::Cancel) != nullptr;
        box->button(button)->click();
    });
}

}  // namespace

// Quit with unsaved edits (the title's *) asks as Open and Presets do: Save / Discard / Cancel.
void UiWindowTest::quitAsksAboutUnsavedEdits() {
    auto w = makeWindow();  // interactive
    QVERIFY(loadAndWait(*w, "A1"));
    w->parameterPanel()->control(P::D_sea)->edit(1300.0);
    QVERIFY(waitUntil([&] { return w->document().isModified(); }));
    bool seen = false;
    answerUnsavedBox(QMessageBox::Cancel, &seen);
    QVERIFY(!w->close());  // Cancel: the window and its edits stay
    QVERIFY(seen);
    QVERIFY(w->isVisible());
    QVERIFY(w->document().isModified());
    seen = false;
    answerUnsavedBox(QMessageBox::Cancel, &seen);
    QVERIFY(!w->mayDiscardEdits(QStringLiteral("load preset A3")));  // the same box for a preset
    QVERIFY(seen);
    seen = false;
    answerUnsavedBox(QMessageBox::Discard, &seen);
    QVERIFY(w->close());
    QVERIFY(seen);
    // nothing modified: no question
    auto clean = makeWindow();
    QVERIFY(!clean->document().isModified());
    QVERIFY(clean->close());
}

// A geometry saved on a larger screen (or grown by a message before this fix) is fitted to the
// screen at the next start instead of putting the docks off it.
void UiWindowTest::aSavedGeometryLargerThanTheScreenIsFitted() {
    QSettings().clear();
    {
        MainWindow big(MainWindow::Options{false, false, {}});
        big.resize(2373, 1000);
        big.show();
        QVERIFY(waitUntil([&] { return big.width() == 2373; }));
        QSettings().setValue(QStringLiteral("mainWindow/geometry"), big.saveGeometry());
    }
    MainWindow w{MainWindow::Options{}};
    w.show();
    const QRect avail = w.screen()->availableGeometry();
    const QSize least = w.minimumSizeHint();
    QVERIFY2(w.width() <= std::max(avail.width(), least.width()) && w.height() <= std::max(avail.height(), least.height()),
             qPrintable(QStringLiteral("%1 x %2 on %3 x %4").arg(w.width()).arg(w.height()).arg(avail.width()).arg(avail.height())));
    QVERIFY(avail.contains(w.geometry().topLeft()));
    QSettings().clear();
}

// An unknown KPI in the Operability criterion gives a long one-line error: it wraps in the tab,
// it does not grow the window (it grew to 2373 px, beyond a 1280 px screen).
void UiWindowTest::aLongMessageNeverWidensTheWindow() {
    auto w = makeWindow();
    w->resize(1280, 800);
    QVERIFY(waitUntil([&] { return w->width() == 1280; }));
    auto* op = w->findChild<OperabilityView*>(QStringLiteral("operabilityView"));
    QVERIFY(op != nullptr);
    w->centralTabs()->setCurrentWidget(op);
    const QString key = QStringLiteral("no_such_kpi_") + QString(200, QLatin1Char('x'));
    op->setRequest(QStringLiteral("1:3:2"), QStringLiteral("8:10:2"), 1, key + QStringLiteral("<=1"));
    QVERIFY(!op->start());
    QVERIFY2(op->statusText().contains(QStringLiteral("no_such_kpi")), qPrintable(op->statusText()));
    QTest::qWait(50);
    QCOMPARE(w->width(), 1280);
    QVERIFY2(w->minimumSizeHint().width() <= 1280, qPrintable(QString::number(w->minimumSizeHint().width())));
    // the same for a long plausibility or record warning in the status bar
    QVERIFY(w->statusBar()->minimumSizeHint().width() <= 1280);
}

// The chart exports write the format of the name's extension, or refuse a name that says
// another (an SVG export named charts.png wrote SVG). The CSV's size estimate is close to the
// file's (the File menu asks before one over 1 GB).
void UiWindowTest::chartExportsFollowTheExtension() {
    auto w = makeWindow();
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 10.0));
    QTemporaryDir dir;
    const QString mismatch = dir.filePath(QStringLiteral("charts.png"));
    QVERIFY(!w->exportChartsSvg(mismatch));
    QVERIFY(!QFileInfo::exists(mismatch));
    QVERIFY2(w->lastError().contains(QStringLiteral("charts.png")) && w->lastError().contains(QStringLiteral(".svg")),
             qPrintable(w->lastError()));
    closeBoxes(*w);
    QVERIFY(!w->exportChartsPng(dir.filePath(QStringLiteral("charts.pdf"))));
    closeBoxes(*w);
    // by the extension, any case
    QVERIFY(w->exportCharts(dir.filePath(QStringLiteral("a.SVG"))));
    QVERIFY(readAll(dir.filePath(QStringLiteral("a.SVG"))).contains("<svg"));
    QVERIFY(w->exportCharts(dir.filePath(QStringLiteral("a.png"))));
    QVERIFY(readAll(dir.filePath(QStringLiteral("a.png"))).startsWith("\x89PNG"));
    QVERIFY(w->exportCharts(dir.filePath(QStringLiteral("a.pdf"))));
    QVERIFY(readAll(dir.filePath(QStringLiteral("a.pdf"))).startsWith("%PDF-"));
    QVERIFY(!w->exportCharts(dir.filePath(QStringLiteral("a.txt"))));
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("a.txt"))));
    closeBoxes(*w);

    const double estimate = w->csvSizeEstimate();
    const QString csv = dir.filePath(QStringLiteral("run.csv"));
    QSignalSpy done(w.get(), &MainWindow::csvExportFinished);
    w->exportCsv(csv);
    QVERIFY(done.wait(10000));
    const double actual = static_cast<double>(QFileInfo(csv).size());
    qInfo("CSV of 10 s: estimate %.0f bytes, file %.0f bytes", estimate, actual);
    QVERIFY2(std::abs(estimate - actual) < 0.15 * actual, qPrintable(QStringLiteral("%1 vs %2").arg(estimate).arg(actual)));
}

QTEST_MAIN(UiWindowTest)
#include "ui_window_test.moc"
