// Issue "charts that hold up": after any resize the charts look exactly as in a window started
// at that size; the wheel over the Parameters dock scrolls instead of editing; KPIs clear on
// every restart and load; the run record is compact and goes away; a saved, edited scenario has
// its own identity; every signal can be plotted; long messages are shortened. Unit systems: every
// quantity, signal, parameter and metric converts in SI, metric drilling and oilfield; a spin box
// round trip in oilfield units stores the same SI value; axes and KPIs carry the chosen unit.
#include <QAbstractSlider>
#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QCheckBox>
#include <QComboBox>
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
#include <QRegularExpression>
#include <QScrollArea>
#include <QSignalSpy>
#include <QScrollBar>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>
#include <QWheelEvent>

#include <array>
#include <cmath>
#include <memory>
#include <optional>

#include "model/analysis/frequency_response.h"
#include "model/analysis/metrics.h"
#include "model/analysis/peak_statistics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "ui/session/messages.h"
#include "ui/session/run_record.h"
#include "ui/session/run_store.h"
#include "ui/session/sim_controller.h"
#include "ui/views/bode_panel.h"
#include "ui/views/spectrum_panel.h"
#include "ui/views/charts/bode_chart.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/kpi_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/param_control.h"
#include "ui/views/parameter_panel.h"
#include "ui/views/plot_panel.h"
#include "ui/views/unit_choice.h"
#include "ui_test_util.h"

using namespace heavelab;
using namespace heavelab::ui;
using heavelab::ui::test::waitUntil;
using heavelab::ui::test::kDt;
using heavelab::ui::test::loadAndWait;
using heavelab::ui::test::runTo;

namespace {
std::unique_ptr<MainWindow> makeWindow(QSize size, const QString& recordBase = QString()) {
    return heavelab::ui::test::makeWindow(size, false, recordBase);
}
}  // namespace

namespace {




QImage chartsImage(MainWindow& w) {
    QTest::qWait(120);  // queued relayouts and a refresh tick
    w.plotPanel()->refreshNow();
    QApplication::processEvents();
    w.plotPanel()->clearCursor();
    QWidget* box = w.plotPanel()->chart(0)->parentWidget();
    return box->grab().toImage().convertToFormat(QImage::Format_RGB32);
}

// Share of pixels that differ by more than a small tolerance in any channel.
double differingFraction(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) return 1.0;
    long diff = 0;
    for (int y = 0; y < a.height(); ++y) {
        const auto* pa = reinterpret_cast<const QRgb*>(a.constScanLine(y));
        const auto* pb = reinterpret_cast<const QRgb*>(b.constScanLine(y));
        for (int x = 0; x < a.width(); ++x) {
            if (std::abs(qRed(pa[x]) - qRed(pb[x])) > 8 || std::abs(qGreen(pa[x]) - qGreen(pb[x])) > 8 ||
                std::abs(qBlue(pa[x]) - qBlue(pb[x])) > 8)
                ++diff;
        }
    }
    return static_cast<double>(diff) / (static_cast<double>(a.width()) * a.height());
}

}  // namespace

class UiLayoutTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QCoreApplication::setOrganizationName(QStringLiteral("HeaveLabTest")); }
    void resizeLooksLikeAFreshWindow();
    void wheelOverParametersScrollsWithoutFocus();
    void kpisClearOnRestartAndLoad();
    void recordLivesInTheCacheAndGoesAway();
    void savedEditedScenarioHasItsOwnIdentity();
    void everySignalCanBePlottedAndTheLayoutIsSaved();
    void hugeErrorTextIsShortened();
    void bodeViewShowsTheLinearModelAndFollowsEdits();
    void spectrumViewShowsTheWelchPsdOfTheMetricWindow();
    void exportsWriteThroughSymlinksNeverReplaceThem();
    void everyQuantityConvertsInEverySystem();
    void everySignalParameterAndMetricHasItsUnit();
    void oilfieldSpinBoxRoundTripStoresTheSameSi();
    void axesReadoutsAndKpisCarryTheChosenUnit();
    void spectrumFollowsTheUnitSystemWhilePaused();
};

// Defect 1: a one-step resize (maximise/restore, xdotool windowsize) must end exactly like a
// window started at that size: same preset, same simulated time, paused.
void UiLayoutTest::resizeLooksLikeAFreshWindow() {
    auto fresh = makeWindow(QSize(1024, 700));
    QVERIFY(loadAndWait(*fresh, "A3"));
    QVERIFY(runTo(*fresh, 30.0));
    const QImage want = chartsImage(*fresh);
    fresh.reset();

    auto w = makeWindow(QSize(1600, 1000));
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 30.0));
    (void)chartsImage(*w);
    for (QSize s : {QSize(1920, 1080), QSize(1024, 700)}) {
        w->resize(s);
        (void)chartsImage(*w);
    }
    const QImage got = chartsImage(*w);
    if (qEnvironmentVariableIsSet("HEAVELAB_TEST_IMAGES")) {
        want.save(QStringLiteral("/tmp/resize-want.png"));
        got.save(QStringLiteral("/tmp/resize-got.png"));
    }
    QCOMPARE(got.size(), want.size());
    QVERIFY2(differingFraction(got, want) < 0.002,
             qPrintable(QStringLiteral("%1 of the pixels differ").arg(differingFraction(got, want))));
}

// Defect 2: five wheel notches over the heave-amplitude slider and the bit-weight spin box must
// scroll the dock, not edit (and not restart) the run; once clicked, the slider takes the wheel.
void UiLayoutTest::wheelOverParametersScrollsWithoutFocus() {
    auto w = makeWindow(QSize(1024, 700));
    QVERIFY(loadAndWait(*w, "A1"));
    auto* scroll = w->findChild<QScrollArea*>(QStringLiteral("parametersScroll"));
    QVERIFY(scroll != nullptr);
    const auto runBefore = w->controller().status().runId;
    ParamControl* amp = w->parameterPanel()->control(P::heave_amp);
    ParamControl* wb = w->parameterPanel()->control(P::W_bit);
    scroll->ensureWidgetVisible(amp, 0, 200);
    QApplication::processEvents();
    QScrollBar* bar = scroll->verticalScrollBar();
    QVERIFY(bar->maximum() > 0);
    auto wheel = [](QWidget* target, int notches) {
        const QPointF pos(target->width() / 2.0, target->height() / 2.0);
        for (int i = 0; i < std::abs(notches); ++i) {
            QWheelEvent e(pos, target->mapToGlobal(pos), QPoint(), QPoint(0, notches > 0 ? 120 : -120),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(target, &e);
        }
    };
    bar->setValue(bar->maximum() / 2);
    const int before = bar->value();
    wheel(amp->slider(), -5);
    wheel(wb->spinBox(), -5);
    QTest::qWait(100);
    QCOMPARE(amp->value(), 0.6);
    QCOMPARE(wb->value(), 60e3);
    QVERIFY2(bar->value() > before, "the wheel scrolled the dock");
    QCOMPARE(w->controller().params()[P::heave_amp], 0.6);
    QCOMPARE(w->controller().status().runId, runBefore);  // nothing restarted
    // focused (clicked or tabbed to): now the wheel is the control's
    amp->slider()->setFocus(Qt::TabFocusReason);
    QVERIFY(amp->slider()->hasFocus());
    wheel(amp->slider(), -1);
    QVERIFY(amp->value() < 0.6);
}

// Defect 3: run P0, pause, load A3: the P0 numbers must be gone at once.
void UiLayoutTest::kpisClearOnRestartAndLoad() {
    auto w = makeWindow(QSize(1600, 1000));
    QVERIFY(loadAndWait(*w, "P0"));
    QVERIFY(runTo(*w, 60.0));
    KpiPanel* kpi = w->kpiPanel();
    QVERIFY(waitUntil([&] { return !kpi->result().metrics.empty(); }));
    const QString p0 = kpi->shownText("bit_pp_kN");
    QVERIFY(p0.endsWith(QStringLiteral("kN")));
    QVERIFY(w->loadPreset(QStringLiteral("A3")));
    QCOMPARE(kpi->shownText("bit_pp_kN"), QStringLiteral("\u2013"));  // cleared at once
    QVERIFY(waitUntil([&] { return w->controller().params() == presetById("A3").params; }));
    QTest::qWait(300);  // results of the old run still queued must not come back
    QVERIFY(kpi->shownText("bit_pp_kN") != p0);
    QVERIFY(runTo(*w, 20.0));
    QVERIFY(waitUntil([&] { return !kpi->result().metrics.empty(); }));
    w->reset();
    QVERIFY(waitUntil([&] { return kpi->shownText("bit_pp_kN") == QStringLiteral("\u2013"); }, 2000));

    // the CLI's window: after 300 s of an unedited A3 run the panel equals heavelab-cli run
    kpi->setMode(KpiMode::kScenarioWindow);
    QVERIFY(runTo(*w, 300.0));
    QVERIFY(waitUntil([&] {
        return kpi->result().mode == KpiMode::kScenarioWindow && !kpi->result().metrics.empty() &&
               !kpi->result().partial;
    }));
    Params p = presetById("A3").params;
    MetricsRecorder rec(p);
    runToEnd(p, rec);
    const MetricList cli = rec.metrics();
    QCOMPARE(kpi->result().metrics.size(), cli.size());
    for (std::size_t i = 0; i < cli.size(); ++i) {
        QCOMPARE(kpi->result().metrics[i].first, cli[i].first);
        QCOMPARE(kpi->result().metrics[i].second, cli[i].second);  // exactly
    }
}

// Defect 5: the record is in the given cache base, compact, and removed with the window.
void UiLayoutTest::recordLivesInTheCacheAndGoesAway() {
    QTemporaryDir base;
    QString dir;
    {
        auto w = makeWindow(QSize(1024, 700), base.path());
        dir = w->controller().recordDirectory();
        QVERIFY(dir.startsWith(base.path()));
        QVERIFY(loadAndWait(*w, "A3"));
        QVERIFY(runTo(*w, 600.0));
        QVERIFY(waitUntil([&] { return w->controller().status().recordBytes > 0; }));
        // the files under the cache base hold the record: whole segment files (created at full
        // size, sparse), all but the last one full, none left of an earlier run
        qint64 bytes = 0;
        for (QDirIterator it(dir, {QStringLiteral("*.f32")}, QDir::Files, QDirIterator::Subdirectories); it.hasNext();)
            bytes += it.nextFileInfo().size();
        const qint64 recordBytes = w->controller().status().recordBytes;
        const qint64 segment = kSegmentRows * kRowBytes;
        QCOMPARE(bytes % segment, qint64{0});
        QVERIFY2(bytes >= recordBytes && bytes < recordBytes + segment,
                 qPrintable(QStringLiteral("%1 bytes in files, record %2").arg(bytes).arg(recordBytes)));
        const double perHour = static_cast<double>(w->controller().status().recordBytes) * 3600.0 / 600.0;
        qInfo("run record: %.1f MB per simulated hour", perHour / 1e6);
        QVERIFY(perHour <= 60e6);
        // panning back over the whole run: the start of the run is still there at full rate
        PlotPanel* plot = w->plotPanel();
        plot->setView(0.0, 10.0);
        plot->refreshNow();
        QCOMPARE(plot->viewStart(), 0.0);
        QVERIFY(!plot->seriesPoints(2, 0).isEmpty());
        QVERIFY(plot->seriesPoints(2, 0).first().x() < 0.01);
    }
    QVERIFY(!QFileInfo::exists(dir));  // removed with the session
}

// Defect 6: a saved, edited preset is a new scenario; the title shows the file.
void UiLayoutTest::savedEditedScenarioHasItsOwnIdentity() {
    auto w = makeWindow(QSize(1600, 1000));
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(!w->isWindowModified());
    w->parameterPanel()->control(P::k6)->edit(1.2e6);
    QVERIFY(waitUntil([&] { return w->controller().params()[P::k6] == 1.2e6; }));
    QVERIFY(waitUntil([&] { return w->isWindowModified(); }));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("medium-rock.json"));
    QVERIFY(w->saveScenario(path));
    const Scenario s = loadScenarioFile(path.toStdString());
    QCOMPARE(QString::fromStdString(s.id), QStringLiteral("medium-rock"));
    QVERIFY(QString::fromStdString(s.title).startsWith(QString::fromStdString(presetById("A3").title)));
    QVERIFY(QString::fromStdString(s.title).endsWith(QStringLiteral("(modified)")));
    QVERIFY2(QString::fromStdString(s.description).contains(QStringLiteral("k6")),
             s.description.c_str());
    QVERIFY(s.params[P::k6] == 1.2e6);
    QVERIFY(w->windowTitle().contains(QStringLiteral("medium-rock.json")));
    QVERIFY(!w->isWindowModified());  // saved: clean again
    // saving an unedited preset keeps its identity
    QVERIFY(loadAndWait(*w, "A1"));
    const QString plain = dir.filePath(QStringLiteral("a1-copy.json"));
    QVERIFY(w->saveScenario(plain));
    QCOMPARE(loadScenarioFile(plain.toStdString()).id, std::string("A1"));
}

// Defect 8: every signal of the catalog can go on any chart; the choice is saved.
void UiLayoutTest::everySignalCanBePlottedAndTheLayoutIsSaved() {
    auto w = makeWindow(QSize(1600, 1000));
    QVERIFY(loadAndWait(*w, "I1"));
    QVERIFY(runTo(*w, 20.0));
    PlotPanel* plot = w->plotPanel();
    for (const TraceInfo& t : traceCatalog()) {
        ChartConfig c = plot->chartConfig(3);
        c.traces = {t.sig};
        c.mode = YMode::kAuto;
        plot->setChartConfig(3, c);
        plot->refreshNow();
        const QList<QPointF> pts = plot->seriesPoints(3, 0);
        QVERIFY2(!pts.isEmpty(), qPrintable(t.label));
        // the drawn value at the end is the recorded one, in display units
        const RunStore& st = w->controller().runStore();
        const double want = static_cast<double>(st.value(st.rows() - 1, t.sig)) * displayScale(t.quantity, false).factor;
        QVERIFY2(std::abs(pts.last().y() - want) <= 1e-9 * std::max(1.0, std::abs(want)), qPrintable(t.label));
        QVERIFY(plot->axisTitle(3, 0).contains(displayScale(t.quantity, false).unit));
    }
    // the sub closure with the sub force on the right axis: the README's trade-off view
    ChartConfig c = plot->chartConfig(3);
    c.traces = {Sig::sub_z, Sig::sub_force};
    plot->setChartConfig(3, c);
    QVERIFY(plot->axisTitle(3, 0).contains(QStringLiteral("[m]")));
    QVERIFY(plot->axisTitle(3, 1).contains(QStringLiteral("[kN]")));
    // the picker offers every signal
    QMenu* menu = plot->optionsButton(3)->menu();
    emit menu->aboutToShow();
    int checkable = 0;
    for (QAction* a : menu->actions()) checkable += a->isCheckable() ? 1 : 0;
    QCOMPARE(checkable, static_cast<int>(kSignalCount) + 3);  // signals + three y modes
    // saved with the layout and restored
    QTemporaryDir dir;
    QSettings s(dir.filePath(QStringLiteral("layout.ini")), QSettings::IniFormat);
    plot->saveLayout(s);
    plot->resetLayout();
    QVERIFY(plot->chartConfig(3).traces == std::vector<Sig>{Sig::rope_load});
    plot->restoreLayout(s);
    QVERIFY((plot->chartConfig(3).traces == std::vector<Sig>{Sig::sub_z, Sig::sub_force}));
}

// Defect 10: a scenario with a 1 MB key gives a short message at once, never a frozen window.
void UiLayoutTest::hugeErrorTextIsShortened() {
    auto w = makeWindow(QSize(1024, 700));
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("huge.json"));
    {
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"schema_version\": 1, \"model\": {\"");
        f.write(QByteArray(1 << 20, 'k'));
        f.write("\": 1}}");
    }
    QVERIFY(!w->openScenario(path));
    QVERIFY(w->lastError().size() <= 2 * kMaxMessageChars);
    QVERIFY(w->lastError().contains(QStringLiteral("huge.json")));
}

// Issue 8 (frequency response): the Bode view draws the model's small-signal response and
// follows an applied edit within 50 ms.
void UiLayoutTest::bodeViewShowsTheLinearModelAndFollowsEdits() {
    auto w = makeWindow(QSize(1600, 1000));
    QVERIFY(loadAndWait(*w, "A3"));
    BodePanel* bode = w->bodePanel();
    w->centralTabs()->setCurrentWidget(bode);
    QVERIFY(waitUntil([&] { return bode->magnitudeChart()->curvePoints(0).size() == kDefaultFreqCount; }));
    QVERIFY(bode->message().isEmpty());
    const auto grid = logFrequencyGrid(kDefaultFreqMinHz, kDefaultFreqMaxHz, kDefaultFreqCount);
    const FrequencyResponse fr = frequencyResponse(buildLinearModel(presetById("A3").params), "heave", grid);
    const QList<QPointF> pts = bode->magnitudeChart()->curvePoints(0);
    for (int k : {0, 100, 250, 399}) {
        QCOMPARE(pts[k].x(), grid[static_cast<std::size_t>(k)]);
        QCOMPARE(pts[k].y(), 20.0 * std::log10(fr.find("bit_load")->mag[static_cast<std::size_t>(k)]));
    }
    QVERIFY(bode->magnitudeChart()->axisTitle(0).contains(QStringLiteral("N/m")));
    QVERIFY(bode->phaseChart()->axisTitle(0).contains(QStringLiteral("\u00b0")));
    qInfo("Bode view: 400 frequencies computed and drawn in %.1f ms", bode->lastComputeMs());
    // the sub: the bit-load response at 1.9 Hz falls by more than 30 dB
    const auto at = [&](double f) {
        const QList<QPointF> p = bode->magnitudeChart()->curvePoints(0);
        for (const QPointF& q : p) if (q.x() >= f) return q.y();
        return 0.0;
    };
    const double before = at(1.9);
    QElapsedTimer clock;
    clock.start();
    w->parameterPanel()->control(P::sub_on)->checkBox()->setChecked(true);
    QVERIFY(waitUntil([&] { return at(1.9) < before - 30.0; }, 2000));
    qInfo("Bode view followed the sub switch after %lld ms", clock.elapsed());
    // the input choice: seal force, per newton
    bode->inputBox()->setCurrentIndex(1);
    QVERIFY(bode->magnitudeChart()->axisTitle(0).contains(QStringLiteral("N/N")));
    if (qEnvironmentVariableIsSet("HEAVELAB_TEST_IMAGES")) {
        bode->inputBox()->setCurrentIndex(0);
        QTest::qWait(100);
        bode->grab().save(QStringLiteral("/tmp/bode.png"));
    }
}

// The spectrum view: A1's heave over its metric window (100 - 200 s, past the ramp) is the
// regular wave, so its Welch PSD peaks at 1/heave_T with area heave_amp^2 / 2 in m^2; the peak
// statistics are those of the same record.
void UiLayoutTest::spectrumViewShowsTheWelchPsdOfTheMetricWindow() {
    auto w = makeWindow(QSize(1280, 800));
    QVERIFY(loadAndWait(*w, "A1"));
    QVERIFY(runTo(*w, 200.0));
    SpectrumPanel* sp = w->spectrumPanel();
    QSignalSpy spy(sp, &SpectrumPanel::computed);
    sp->signalBox()->setCurrentIndex(static_cast<int>(Sig::heave));
    w->centralTabs()->setCurrentWidget(sp);
    QVERIFY(waitUntil([&] { return !spy.isEmpty() && !sp->busy(); }));
    // the UI thread only copies the record; the transforms run on the panel's own thread
    QElapsedTimer clock;
    clock.start();
    sp->refresh();
    const qint64 copyNs = clock.nsecsElapsed();
    QVERIFY(sp->busy());
    QVERIFY(waitUntil([&] { return spy.size() >= 2 && !sp->busy(); }));
    qInfo("Spectrum view: 20 000 samples x 3 signals copied on the UI thread in %.2f ms, shown after %lld ms",
          static_cast<double>(copyNs) * 1e-6, clock.elapsed());
    // 20 000 samples: 4096-sample segments, resolution 200 / 4096 Hz
    QVERIFY2(sp->info().contains(QStringLiteral("t = 100.0 \u2013 200.0 s")), qPrintable(sp->info()));
    QVERIFY2(sp->info().contains(QStringLiteral("Hann window, 50 % overlap, 4096-sample segments (20.48 s), 8 averaged, "
                                                "resolution 0.04883 Hz")),
             qPrintable(sp->info()));
    QCOMPARE(sp->chart()->axisTitle(0), QStringLiteral("PSD [m\u00b2/Hz]"));
    const QList<QPointF> pts = sp->chart()->curvePoints(0);
    QVERIFY(!pts.isEmpty());
    const double df = 200.0 / 4096.0;
    QCOMPARE(pts.front().x(), df);
    double area = 0, fPeak = 0, peak = 0;
    for (const QPointF& p : pts) {
        if (p.x() < 0.3) area += p.y() * df;
        if (p.y() > peak) {
            peak = p.y();
            fPeak = p.x();
        }
    }
    const Params& a1 = presetById("A1").params;
    QVERIFY(std::abs(fPeak - 1.0 / a1[P::heave_T]) <= df);
    QVERIFY2(std::abs(area - a1[P::heave_amp] * a1[P::heave_amp] / 2) < 0.02 * 0.18, qPrintable(QString::number(area)));
    // the bit load's statistics from the same float record
    const RunStore& store = w->controller().runStore();
    std::vector<double> bit;
    for (long k = store.lowerBound(100.0); k < store.rows(); ++k) bit.push_back(store.value(k, Sig::bit_load));
    const PeakStatistics st = peakStatistics(bit, kDt);
    const QString want = QStringLiteral("\u03c3 %1 kN, T_z %2 s, largest %3 kN, most probable maximum in 3 h %4 kN")
                             .arg(QString::number(st.std * 1e-3, 'f', 2), QString::number(st.upcrossingPeriod, 'g', 4),
                                  QString::number(st.observedMax * 1e-3, 'f', 2),
                                  QString::number(mostProbableMaximum(st, 10800.0) * 1e-3, 'f', 2));
    QVERIFY2(sp->peaks().contains(want), qPrintable(sp->peaks() + QStringLiteral(" / ") + want));
}

// Issue 7 for the GUI: an export to a symlink writes its target and keeps the link (the one
// atomic writer of the model); a refused path leaves everything as it was.
void UiLayoutTest::exportsWriteThroughSymlinksNeverReplaceThem() {
    auto w = makeWindow(QSize(1024, 700));
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 5.0));
    QTemporaryDir dir;
    for (const QString& ext : {QStringLiteral("png"), QStringLiteral("svg"), QStringLiteral("csv"), QStringLiteral("json")}) {
        const QString target = dir.filePath(QStringLiteral("real.") + ext);
        const QString link = dir.filePath(QStringLiteral("link.") + ext);
        {
            QFile f(target);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("old");
        }
        QVERIFY(QFile::link(target, link));
        if (ext == QLatin1String("png")) QVERIFY(w->exportChartsPng(link));
        if (ext == QLatin1String("svg")) QVERIFY(w->exportChartsSvg(link));
        if (ext == QLatin1String("json")) QVERIFY(w->saveScenario(link));
        if (ext == QLatin1String("csv")) {
            QSignalSpy done(w.get(), &MainWindow::csvExportFinished);
            w->exportCsv(link);
            QVERIFY(done.wait(20000));
            QVERIFY(done.first().at(0).toBool());
        }
        QVERIFY2(QFileInfo(link).isSymLink(), qPrintable(ext));  // the link stays a link
        QFile f(target);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY2(f.size() > 100, qPrintable(ext));  // and its target has the new content
    }
}

// ---- unit systems

namespace {

// A unit's SI factor and dimension (exponents of kg, m, s), parsed from its text with factors
// typed here from NIST SP 811 (not taken from the unit table under test).
struct Parsed {
    bool ok = true;
    double si = 1;
    std::array<int, 3> dim{};  // kg, m, s
};

Parsed parseUnit(const QString& unit, bool tonneIsMass) {
    struct Token {
        const char* name;
        double si;
        std::array<int, 3> dim;
    };
    const double lbf = 0.45359237 * 9.80665;
    const Token tokens[] = {
        {"m", 1, {0, 1, 0}},         {"mm", 1e-3, {0, 1, 0}},           {"ft", 0.3048, {0, 1, 0}},
        {"in", 0.0254, {0, 1, 0}},   {"cm", 0.01, {0, 1, 0}},           {"s", 1, {0, 0, 1}},
        {"ms", 1e-3, {0, 0, 1}},     {"Hz", 1, {0, 0, -1}},             {"rad", 1, {0, 0, 0}},
        {"kg", 1, {1, 0, 0}},        {"g", 1e-3, {1, 0, 0}},            {"lb", 0.45359237, {1, 0, 0}},
        {"N", 1, {1, 1, -2}},        {"kN", 1e3, {1, 1, -2}},           {"lbf", lbf, {1, 1, -2}},
        {"klbf", 1e3 * lbf, {1, 1, -2}},
        {"Pa", 1, {1, -1, -2}},      {"MPa", 1e6, {1, -1, -2}},         {"bar", 1e5, {1, -1, -2}},
        {"psi", lbf / (0.0254 * 0.0254), {1, -1, -2}},
        {"ppg", 0.45359237 / (231 * 0.0254 * 0.0254 * 0.0254), {1, -3, 0}},  // lb per US gallon of 231 in³
    };
    Parsed p;
    if (unit.isEmpty()) return p;
    const QStringList parts = unit.split(QLatin1Char('/'));
    if (parts.size() > 2) return {false};
    for (int side = 0; side < parts.size(); ++side) {
        const int sign = side == 0 ? 1 : -1;
        for (QString tok : parts[side].split(QChar(0x00b7))) {
            int power = 1;
            if (tok.endsWith(QChar(0x00b2))) power = 2;
            if (tok.endsWith(QChar(0x00b3))) power = 3;
            if (power > 1) tok.chop(1);
            if (tok == QLatin1String("1") && side == 0) continue;
            double si = 0;
            std::array<int, 3> dim{};
            if (tok == QLatin1String("t")) {
                si = tonneIsMass ? 1e3 : 9.80665e3;
                dim = tonneIsMass ? std::array<int, 3>{1, 0, 0} : std::array<int, 3>{1, 1, -2};
            }
            for (const Token& t : tokens)
                if (tok == QLatin1String(t.name)) si = t.si, dim = t.dim;
            if (si == 0) return {false};
            p.si *= std::pow(si, sign * power);
            for (int i = 0; i < 3; ++i) p.dim[static_cast<std::size_t>(i)] += sign * power * dim[static_cast<std::size_t>(i)];
        }
    }
    return p;
}

QString systemText(UnitSystem u, Quantity q, bool fine) {
    return QStringLiteral("%1 / %2%3").arg(unitSystemKey(u), quantityName(q), fine ? QStringLiteral(" (fine)") : QString());
}

}  // namespace

void UiLayoutTest::everyQuantityConvertsInEverySystem() {
    for (std::size_t i = 0; i < kQuantityCount; ++i) {
        const auto q = static_cast<Quantity>(i);
        for (bool fine : {false, true}) {
            const UnitScale si = unitScale(UnitSystem::kSi, q, fine);
            const Parsed ps = parseUnit(si.unit, q == Quantity::kMass);
            QVERIFY2(ps.ok, qPrintable(systemText(UnitSystem::kSi, q, fine) + QStringLiteral(": ") + si.unit));
            for (UnitSystem u : kUnitSystems) {
                const UnitScale s = unitScale(u, q, fine);
                const QString what = systemText(u, q, fine) + QStringLiteral(": ") + s.unit;
                const Parsed p = parseUnit(s.unit, q == Quantity::kMass);
                QVERIFY2(p.ok, qPrintable(what));
                // the same physical dimension as the SI unit, and the factor its name says
                QVERIFY2(p.dim == ps.dim, qPrintable(what));
                QVERIFY2(std::abs(s.siPerUnit - p.si) <= 1e-14 * p.si, qPrintable(what));
                QVERIFY2(s.decimals >= 0 && s.decimals <= 8, qPrintable(what));
                // nothing falls through to SI: oilfield shows no metric unit, metric drilling
                // no kN or MPa
                const QStringList tokens = s.unit.split(QRegularExpression(QStringLiteral("[/\u00b7\u00b2\u00b3]")),
                                                        Qt::SkipEmptyParts);
                const QStringList metricOnly{QStringLiteral("m"), QStringLiteral("mm"), QStringLiteral("kN"),
                                             QStringLiteral("N"), QStringLiteral("MPa"), QStringLiteral("kg"),
                                             QStringLiteral("t"), QStringLiteral("bar"), QStringLiteral("cm"),
                                             QStringLiteral("g")};
                for (const QString& t : tokens) {
                    if (u == UnitSystem::kOilfield) QVERIFY2(!metricOnly.contains(t), qPrintable(what));
                    if (u == UnitSystem::kMetric)
                        QVERIFY2(t != QLatin1String("kN") && t != QLatin1String("MPa"), qPrintable(what));
                }
            }
        }
    }
    // the exact factors the docs cite
    QCOMPARE(unitScale(UnitSystem::kOilfield, Quantity::kForce).siPerUnit, 4448.2216152605);
    QCOMPARE(unitScale(UnitSystem::kOilfield, Quantity::kLength).siPerUnit, 0.3048);
    // psi is lbf/in² by definition: 6894.757293168361 Pa, the quoted 6894.757293168 to 13 digits
    QVERIFY(std::abs(unitScale(UnitSystem::kOilfield, Quantity::kPressure).siPerUnit - 6894.757293168) < 1e-9);
    QCOMPARE(unitScale(UnitSystem::kMetric, Quantity::kForce).siPerUnit, 9806.65);
    QCOMPARE(unitScale(UnitSystem::kMetric, Quantity::kPressure).unit, QStringLiteral("bar"));
    // resolution kept: 0.01 kN -> 0.001 t or klbf; 0.0001 MPa -> 0.001 bar, 0.01 psi
    QCOMPARE(unitScale(UnitSystem::kMetric, Quantity::kForce).decimals, 3);
    QCOMPARE(unitScale(UnitSystem::kOilfield, Quantity::kForce).decimals, 3);
    QCOMPARE(unitScale(UnitSystem::kMetric, Quantity::kPressure).decimals, 3);
    QCOMPARE(unitScale(UnitSystem::kOilfield, Quantity::kPressure).decimals, 2);
    for (UnitSystem u : kUnitSystems) QCOMPARE(parseUnitSystem(unitSystemKey(u)), std::optional(u));
    QVERIFY(!parseUnitSystem(u"imperial"));
}

void UiLayoutTest::everySignalParameterAndMetricHasItsUnit() {
    struct Restore {
        ~Restore() { setCurrentUnitSystem(UnitSystem::kSi); }
    } restore;
    // every parameter unit of the model's table is a known quantity
    for (const ParamSpec& s : paramTable())
        QVERIFY2(quantityOfSiUnit(s.unit).has_value(), qPrintable(qstr(s.key) + QStringLiteral(" [") + qstr(s.unit) + ']'));
    // the SI system shows the rig's units the controls always showed
    QCOMPARE(displayUnit(P::W_bit, UnitSystem::kSi).unit, QStringLiteral("kN"));
    QCOMPARE(displayUnit(P::k2, UnitSystem::kSi).unit, QStringLiteral("kN/m"));
    QCOMPARE(displayUnit(P::c2, UnitSystem::kSi).unit, QStringLiteral("kN\u00b7s/m"));
    QCOMPARE(displayUnit(P::p0, UnitSystem::kSi).unit, QStringLiteral("MPa"));
    QCOMPARE(displayUnit(P::tau_d, UnitSystem::kSi).unit, QStringLiteral("ms"));
    QCOMPARE(displayUnit(P::W_bit, UnitSystem::kSi).decimals, 1);  // the table's displayDecimals
    QCOMPARE(displayUnit(P::D_sea, UnitSystem::kOilfield).unit, QStringLiteral("ft"));
    QCOMPARE(displayUnit(P::mu_hw, UnitSystem::kOilfield).unit, QStringLiteral("lb/ft"));
    for (UnitSystem u : kUnitSystems) {
        setCurrentUnitSystem(u);
        for (const TraceInfo& t : traceCatalog()) {
            // the catalog's quantity is the model's: one conversion per signal
            const SignalSpec& spec = signalSpec(t.sig);
            QCOMPARE(quantityOfSiUnit(spec.unit), std::optional(t.quantity));
            for (bool fine : {false, true}) {
                const DisplayScale d = displayScale(t.quantity, fine);
                const UnitScale s = unitScale(u, t.quantity, fine);
                QCOMPARE(d.unit, s.unit);
                QCOMPARE(d.factor, 1.0 / s.siPerUnit);
            }
        }
        // every metric with a unit in its name converts (the KPIs, sweep and operability views)
        for (const std::string& name : metricNames(true)) {
            const std::optional<MetricUnit> m = metricUnit(name);
            const QString last = qstr(name).section(QLatin1Char('_'), -1);
            const bool named = last == QLatin1String("kN") || last == QLatin1String("m") || last == QLatin1String("mm");
            QCOMPARE(m.has_value(), named);
            if (!m) continue;
            const ShownMetric shown = shownMetric(name, 2.5);
            const UnitScale s = unitScale(u, m->quantity, m->fine);
            QCOMPARE(shown.unit, s.unit);
            QVERIFY2(std::abs(shown.value * s.siPerUnit - 2.5 * m->siPerMetricUnit) <= 1e-12 * m->siPerMetricUnit,
                     name.c_str());
        }
    }
    // a value of the SI system passes through untouched (the CLI's numbers)
    setCurrentUnitSystem(UnitSystem::kSi);
    QCOMPARE(shownMetric("bit_pp_kN", 0.1).value, 0.1);
    QCOMPARE(displayScale(Quantity::kForce, false).factor, 1e-3);
    QCOMPARE(displayScale(Quantity::kLength, true).factor, 1e3);
}

void UiLayoutTest::oilfieldSpinBoxRoundTripStoresTheSameSi() {
    UnitChoice& units = UnitChoice::instance();
    struct Restore {
        ~Restore() { UnitChoice::instance().set(UnitSystem::kSi); }
    } restore;
    ParamControl wob(P::W_bit);
    ParamControl depth(P::D_sea);
    QSignalSpy edits(&wob, &ParamControl::edited);
    wob.setValue(60000.0);
    depth.setValue(1200.0);
    units.set(UnitSystem::kOilfield);
    // a change of units never edits: the stored values stay bit for bit, the picture converts
    QCOMPARE(edits.count(), 0);
    QVERIFY(wob.value() == 60000.0);
    QVERIFY(depth.value() == 1200.0);
    QCOMPARE(wob.spinBox()->suffix(), QStringLiteral(" klbf"));
    QCOMPARE(wob.labelText(), QStringLiteral("Weight on bit setpoint [klbf]"));
    QCOMPARE(wob.spinBox()->decimals(), 2);  // 0.1 kN -> 0.01 klbf
    QCOMPARE(wob.spinBox()->value(), 13.49);  // 60 kN = 13.4885 klbf
    QCOMPARE(depth.spinBox()->suffix(), QStringLiteral(" ft"));
    const double q = std::pow(10.0, depth.spinBox()->decimals());
    QCOMPARE(depth.spinBox()->value(), std::round(1200.0 / 0.3048 * q) / q);  // 3937 ft
    // typed in oilfield units: stored as typed x the cited factor, rounded once, to the last bit
    // (QCOMPARE on doubles is fuzzy: these compare with ==)
    wob.spinBox()->setValue(20.0);
    QCOMPARE(edits.count(), 1);
    QVERIFY(wob.value() == 20.0 * 4448.2216152605);
    wob.spinBox()->setValue(13.49);  // 13.49 / (1 / 4448.2216152605) is one bit off this
    QCOMPARE(edits.count(), 2);
    QVERIFY(wob.value() == 13.49 * 4448.2216152605);
    QVERIFY(edits.last().at(1).toDouble() == 13.49 * 4448.2216152605);
    const double typed = wob.value();
    // through SI and back: the spin box reads what was typed, the value is untouched
    units.set(UnitSystem::kSi);
    QCOMPARE(wob.spinBox()->suffix(), QStringLiteral(" kN"));
    QVERIFY(wob.spinBox()->value() == 60.0);  // 60.0065 kN at 1 decimal
    units.set(UnitSystem::kOilfield);
    QVERIFY(wob.spinBox()->value() == 13.49);
    QVERIFY(wob.value() == typed);
    QCOMPARE(edits.count(), 2);
    // the slider's steps land on values the spin box shows exactly
    wob.slider()->setValue(ParamControl::kSliderSteps / 3);
    const double fromSlider = wob.value();
    QVERIFY(fromSlider == wob.spinBox()->value() * 4448.2216152605);
    units.set(UnitSystem::kMetric);
    QCOMPARE(wob.spinBox()->suffix(), QStringLiteral(" t"));
    QVERIFY(wob.value() == fromSlider);
}

void UiLayoutTest::axesReadoutsAndKpisCarryTheChosenUnit() {
    struct Restore {
        ~Restore() { UnitChoice::instance().set(UnitSystem::kSi); }
    } restore;
    auto w = makeWindow(QSize(1280, 800));
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(runTo(*w, 12.0));
    PlotPanel* plot = w->plotPanel();
    auto menu = w->menuBar()->findChild<QMenu*>(QStringLiteral("unitsMenu"));
    QVERIFY(menu != nullptr);
    QCOMPARE(menu->actions().size(), 3);
    QVERIFY(plot->axisTitle(2, 0).endsWith(QStringLiteral("[kN]")));
    const RunStore& st = w->controller().runStore();
    const double lastBit = static_cast<double>(st.value(st.rows() - 1, Sig::bit_load));
    plot->refreshNow();
    const double kn = plot->seriesPoints(2, 0).last().y();
    QVERIFY(std::abs(kn - lastBit * 1e-3) <= 1e-9 * std::abs(kn));
    menu->actions().at(2)->trigger();  // oilfield, as a user picks it
    QCOMPARE(currentUnitSystem(), UnitSystem::kOilfield);
    plot->refreshNow();
    QCOMPARE(plot->axisTitle(0, 0), QStringLiteral("\u0394 Position [in]"));
    QCOMPARE(plot->axisTitle(2, 0), QStringLiteral("Force [klbf]"));
    QCOMPARE(plot->axisTitle(1, 0), QStringLiteral("Position [ft]"));
    const double klbf = plot->seriesPoints(2, 0).last().y();
    QVERIFY(std::abs(klbf - lastBit / 4448.2216152605) <= 1e-9 * std::abs(klbf));
    // a fixed range is kept in the layout's kN and drawn in klbf
    ChartConfig fixed = plot->chartConfig(2);
    fixed.mode = YMode::kFixed;
    fixed.fixedLo = 0;
    fixed.fixedHi = 100;
    plot->setChartConfig(2, fixed);
    QCOMPARE(plot->chart(2)->yRange(0).hi, 100e3 / 4448.2216152605);
    QCOMPARE(plot->chart(2)->yRange(0).lo, 0.0);
    // the KPI dock: the bit load's peak-to-peak in klbf
    QVERIFY(waitUntil([&] { return !w->kpiPanel()->shownText("bit_pp_kN").startsWith(QChar(0x2013)); }, 5000));
    QVERIFY(w->kpiPanel()->shownText("bit_pp_kN").endsWith(QStringLiteral(" klbf")));
    QVERIFY(w->kpiPanel()->shownText("stroke_pp_m").endsWith(QStringLiteral(" ft")));
    // the parameter panel's labels follow
    QVERIFY(w->parameterPanel()->findChildren<QLabel*>().size() > 0);
    bool found = false;
    for (QLabel* l : w->parameterPanel()->findChildren<QLabel*>())
        if (l->text() == QStringLiteral("Weight on bit setpoint [klbf]")) found = true;
    QVERIFY(found);
    // saved with the window's settings, read back by the next one
    QSettings s;
    UnitChoice::instance().save(s);
    QCOMPARE(s.value(QStringLiteral("units")).toString(), QStringLiteral("oilfield"));
    UnitChoice::instance().set(UnitSystem::kSi);
    UnitChoice::instance().restore(s);
    QCOMPARE(currentUnitSystem(), UnitSystem::kOilfield);
    s.remove(QStringLiteral("units"));
}

// The spectrum of a paused run follows View -> Units: the axis names the load unit squared per
// hertz and the density scales by the square of the unit factor (a kN is 1000 / 4448.22 klbf
// and 1 / 9.80665 t); the peak statistics read in the same unit.
void UiLayoutTest::spectrumFollowsTheUnitSystemWhilePaused() {
    struct Restore {
        ~Restore() { UnitChoice::instance().set(UnitSystem::kSi); }
    } restore;
    auto w = makeWindow(QSize(1280, 800));
    QVERIFY(loadAndWait(*w, "A1"));
    QVERIFY(runTo(*w, 30.0));
    SpectrumPanel* sp = w->spectrumPanel();
    QSignalSpy spy(sp, &SpectrumPanel::computed);
    w->centralTabs()->setCurrentWidget(sp);
    QVERIFY(waitUntil([&] { return !spy.isEmpty() && !sp->busy(); }));
    QCOMPARE(sp->chart()->axisTitle(0), QStringLiteral("PSD [kN\u00b2/Hz]"));
    const QList<QPointF> si = sp->chart()->curvePoints(0);
    QVERIFY(!si.isEmpty());
    const struct {
        UnitSystem u;
        const char* title;
        const char* unit;
        double kNPerUnit;
    } systems[] = {{UnitSystem::kOilfield, "PSD [klbf\u00b2/Hz]", " klbf", 4.4482216152605},
                   {UnitSystem::kMetric, "PSD [t\u00b2/Hz]", " t", 9.80665}};
    for (const auto& s : systems) {
        const qsizetype before = spy.size();
        UnitChoice::instance().set(s.u);
        QVERIFY(waitUntil([&] { return spy.size() > before && !sp->busy(); }));
        QCOMPARE(sp->chart()->axisTitle(0), QString::fromUtf8(s.title));
        const QList<QPointF> pts = sp->chart()->curvePoints(0);
        QCOMPARE(pts.size(), si.size());
        for (qsizetype k = 0; k < pts.size(); k += 7) {
            QCOMPARE(pts[k].x(), si[k].x());
            const double want = si[k].y() / (s.kNPerUnit * s.kNPerUnit);
            QVERIFY2(std::abs(pts[k].y() - want) <= 1e-9 * want, qPrintable(QString::number(pts[k].y())));
        }
        QVERIFY2(sp->peaks().contains(QStringLiteral("largest")) && sp->peaks().contains(QString::fromUtf8(s.unit) + QStringLiteral(",")),
                 qPrintable(sp->peaks()));
    }
}

QTEST_MAIN(UiLayoutTest)
#include "ui_layout_test.moc"
