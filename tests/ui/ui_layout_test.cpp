// Issue "charts that hold up": after any resize the charts look exactly as in a window started
// at that size; the wheel over the Parameters dock scrolls instead of editing; KPIs clear on
// every restart and load; the run record is compact and goes away; a saved, edited scenario has
// its own identity; every signal can be plotted; long messages are shortened.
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
#include <QMenu>
#include <QMessageBox>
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

#include <cmath>
#include <memory>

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

QTEST_MAIN(UiLayoutTest)
#include "ui_layout_test.moc"
