// The study tabs: a 2 x 2 sweep in the GUI gives exactly `heavelab-cli sweep`'s CSV;
// Cancel stops it and shows the finished part (each shown KPI equal to a lone run of its case);
// the operability tables of a tiny study equal `heavelab-cli operability`'s per-cell table
// (mean, worst, PASS/FAIL) and CSV, for lane A and lane B side by side; clicking a case or a
// cell loads its parameters. With HEAVELAB_DOCS_DIR set, also writes the README's picture
// operability.png of the tables (J1 without sub, I1 with sub on J1's sea).
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QTableWidget>
#include <QStackedWidget>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QLabel>
#include <QFontMetrics>
#include <QFontMetricsF>
#include <QImage>
#include <QTest>
#include <QThread>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include "model/run/lanes.h"
#include "model/analysis/metrics.h"
#include "model/study/case_run.h"
#include "model/io/scenario.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/study/heat_map.h"
#include "ui/views/study/operability_cells.h"
#include "ui/views/study/operability_view.h"
#include "ui/views/study/sweep_plot.h"
#include "ui/views/study/sweep_view.h"
#include "ui/session/messages.h"
#include "ui/views/axis_scaler.h"
#include "ui/views/kpi_catalog.h"
#include "ui/views/report/report_document.h"
#include "ui/views/report/report_sections.h"
#include "ui/views/report/run_report.h"
#include "ui_test_util.h"

using namespace heavelab;
using namespace heavelab::ui;
using namespace heavelab::ui::test;

namespace {

struct Cli {
    QString out;
    int code = -1;
    double wallSeconds = 0;
};

Cli runCli(const QStringList& args) {
    QProcess p;
    QElapsedTimer t;
    t.start();
    p.start(QStringLiteral(HEAVELAB_CLI_PATH), args);
    Cli r;
    if (!p.waitForFinished(300000)) return r;
    r.wallSeconds = static_cast<double>(t.nsecsElapsed()) * 1e-9;
    r.code = p.exitCode();
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    if (r.code != 0) r.out += QString::fromUtf8(p.readAllStandardError());
    return r;
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

SweepView* sweepOf(MainWindow& w) { return w.findChild<SweepView*>(QStringLiteral("sweepView")); }
OperabilityView* operabilityOf(MainWindow& w) { return w.findChild<OperabilityView*>(QStringLiteral("operabilityView")); }

QString g4(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.4g", v);
    return QString::fromLatin1(b);
}

}  // namespace

class UiStudyTest : public QObject {
    Q_OBJECT
private slots:
    void sweep2x2EqualsTheCli();
    void wideLinearSweepDrawsAtOnceWithRoundTicks();
    void cancelStopsAndShowsThePart();
    void operabilityTablesEqualTheCli();
    void operabilityCellsShowVerdictAndKeepTheirColourWhenSelected();
    void operabilityScatterShowsEachLanesFraction();
    void heatMapLabelsAreRoundAndNeverTouch();
    void reportLeavesOutStudiesOfAnEarlierScenario();
    void operabilityTablesReadWholeAt1280x800();
};

void UiStudyTest::sweep2x2EqualsTheCli() {
    auto w = makeWindow(QSize(1600, 1000), false);
    QVERIFY(loadAndWait(*w, "I1"));
    SweepView* v = sweepOf(*w);
    QVERIFY(v != nullptr);
    w->centralTabs()->setCurrentWidget(v);
    v->setAxes({QStringLiteral("k6"), 1.2e6, 3.6e6, 2, false}, SweepView::AxisInput{QStringLiteral("k_bs"), 1e4, 3e4, 2, false});
    v->setKpi(QStringLiteral("bit_pp_kN"));
    v->setJobs(1);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(v->start());
    QVERIFY(waitUntil([&] { return !v->running(); }, 120000));
    const double gui = static_cast<double>(clock.nsecsElapsed()) * 1e-9;
    QCOMPARE(v->finishedCount(), std::size_t{4});
    QCOMPARE(v->progressBar()->value(), 4);
    QCOMPARE(v->progressBar()->maximum(), 4);
    const Cli cli = runCli({QStringLiteral("sweep"), QStringLiteral("--preset"), QStringLiteral("I1"), QStringLiteral("--param"),
                            QStringLiteral("k6=1.2e6:3.6e6:2"), QStringLiteral("--param"), QStringLiteral("k_bs=1e4:3e4:2"),
                            QStringLiteral("-j"), QStringLiteral("1"), QStringLiteral("-q")});
    QCOMPARE(cli.code, 0);
    qInfo("2x2 sweep of I1 (300 s cases), 1 job: GUI %.2f s (live view running), CLI %.2f s (process)", gui, cli.wallSeconds);
    QCOMPARE(v->csvText(), cli.out);  // every column, every digit
    QTemporaryDir dir;
    const QString csv = dir.filePath(QStringLiteral("s.csv"));
    QCOMPARE(v->exportCsv(csv), QString());
    QCOMPARE(QString::fromUtf8(readAll(csv)), cli.out);
    QCOMPARE(v->exportPng(dir.filePath(QStringLiteral("s.png"))), QString());
    QVERIFY(readAll(dir.filePath(QStringLiteral("s.png"))).startsWith("\x89PNG"));
    QCOMPARE(v->exportSvg(dir.filePath(QStringLiteral("s.svg"))), QString());
    QVERIFY(readAll(dir.filePath(QStringLiteral("s.svg"))).contains("<svg"));

    // the heat map: rows k6, columns k_bs; the cell colours follow the KPI's order
    HeatMap* heat = v->heatMap();
    QCOMPARE(heat->rows(), 2);
    QCOMPARE(heat->columns(), 2);
    for (std::size_t i = 0; i < 4; ++i) QCOMPARE(heat->value(static_cast<int>(i / 2), static_cast<int>(i % 2)), v->kpiOf(i));
    // the hover: the case's values and the KPI by name, unit and 4 significant digits
    QCOMPARE(caseValuesText(v->sweep(), 3), QStringLiteral("k6 = 3.6e+06 N/m, k_bs = 30000 N/m"));
    QCOMPARE(v->caseText(3), QStringLiteral("case 3: k6 = 3.6e+06 N/m, k_bs = 30000 N/m: Bit load peak-to-peak = %1 kN")
                                 .arg(significantText(v->kpiOf(3), 4)));
    // the report lists the sweep: its four cases at display precision
    const QString report = buildRunReport(*w, reportLanes(*w), {LaneKpis{{}, QStringLiteral("not run here")}}).plainText();
    const QString section = report.mid(report.indexOf(QStringLiteral("\nSweep\n")));
    QVERIFY2(section.contains(QStringLiteral("4 of 4 cases ran")),
             qPrintable(section.left(400)));
    for (std::size_t i = 0; i < 4; ++i) {
        const auto c = v->sweep().coordinates(i);
        const QString row = QStringLiteral("%1\t%2\t%3\t%4").arg(i).arg(c[0] == 0 ? QStringLiteral("1.2e+06") : QStringLiteral("3.6e+06"),
                                                                c[1] == 0 ? QStringLiteral("10000") : QStringLiteral("30000"),
                                                                significantText(v->kpiOf(i), 4));
        QVERIFY2(section.contains(row), qPrintable(row));
    }
    // clicking case 3 (k6 3.6e6, k_bs 3e4) adds it as lane B: its parameters on lane A's sea
    const Params want = onTheSeaOf(v->sweep().paramsFor(3), w->controller().params(0));
    QVERIFY(waitUntil([&] { return heat->isVisible() && heat->width() > 100; }));
    QTest::mouseClick(heat, Qt::LeftButton, {}, heat->cellRect(1, 1).center().toPoint());
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 2 && w->controller().params(1) == want; }));
    QCOMPARE(w->controller().params(1)[P::k6], 3.6e6);
    QCOMPARE(w->controller().params(1)[P::k_bs], 3e4);
}

void UiStudyTest::wideLinearSweepDrawsAtOnceWithRoundTicks() {
    // k6 = 1e5 ... 1e7 on a linear axis after the chart's first range 0 ... 1: the new range must
    // not meet the old 0.1 step (ten million tick items, a frozen window)
    QWidget owner;
    owner.resize(900, 500);
    SweepPlot plot(&owner);
    plot.widget()->resize(900, 500);
    owner.show();
    study::Sweep sweep;
    sweep.axes.push_back(study::rangeAxis(paramSpec(P::k6), 1e5, 1e7, 5, false));
    QElapsedTimer clock;
    clock.start();
    plot.rebuild(sweep, false, QStringLiteral("off_bottom_frac"));
    plot.show(sweep, {0.0, 0.01, 0.02, 0.03, 0.25}, QStringLiteral("off_bottom_frac"));
    QVERIFY2(clock.elapsed() < 2000, qPrintable(QString::number(clock.elapsed())));
    ChartWidget* c = plot.line();
    // the KPI in its display unit (%), named as in the KPI dock
    QCOMPARE(c->axisTitle(0), QStringLiteral("Time off bottom [%]"));
    QCOMPARE(c->linePoints(0).back().y(), 25.0);
    // the end cases inside the frame
    QVERIFY(c->xOfTime(1e5) - c->plotArea().left() >= 3.0 && c->plotArea().right() - c->xOfTime(1e7) >= 3.0);
}

void UiStudyTest::cancelStopsAndShowsThePart() {
    auto w = makeWindow(QSize(1600, 1000), false);
    QVERIFY(loadAndWait(*w, "A3"));
    SweepView* v = sweepOf(*w);
    w->centralTabs()->setCurrentWidget(v);
    v->setAxes({QStringLiteral("k6"), 1e6, 4e6, 12, true});
    v->setKpi(QStringLiteral("bit_pp_kN"));
    v->setJobs(1);
    QVERIFY(v->start());
    QVERIFY(waitUntil([&] { return v->finishedCount() >= 1; }, 60000));
    QVERIFY(v->cancelButton()->isEnabled());
    v->cancel();
    QVERIFY(waitUntil([&] { return !v->running(); }, 60000));
    const std::size_t n = v->finishedCount();
    QVERIFY2(n >= 1 && n < 12, qPrintable(QString::number(n)));
    QVERIFY(v->statusText().contains(QStringLiteral("Cancelled")));
    QVERIFY(!v->cancelButton()->isEnabled());
    // the line plot shows exactly the finished cases, each equal to a lone run of its case
    const QList<QPointF> pts = v->lineChart()->linePoints(0);
    QCOMPARE(static_cast<std::size_t>(pts.size()), n);
    // the first and last cases' dots (6 px) lie inside the frame, not on its edge
    {
        ChartWidget* c = v->lineChart();
        const double first = std::stod(v->sweep().axes[0].texts().front()), last = std::stod(v->sweep().axes[0].texts().back());
        QVERIFY2(c->xOfTime(first) - c->plotArea().left() >= 3.0 && c->plotArea().right() - c->xOfTime(last) >= 3.0,
                 qPrintable(QStringLiteral("%1 .. %2 in %3 .. %4").arg(c->xOfTime(first)).arg(c->xOfTime(last))
                                .arg(c->plotArea().left()).arg(c->plotArea().right())));
        QCOMPARE(c->axisTitle(0), QStringLiteral("Bit load peak-to-peak [kN]"));
        const NiceRange y = c->yRange(0);  // ticks at round values
        const double m = y.step / std::pow(10.0, std::floor(std::log10(y.step) + 1e-12));
        QVERIFY(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 2.5) < 1e-9 || std::abs(m - 5) < 1e-9);
        QVERIFY(std::abs(y.lo / y.step - std::round(y.lo / y.step)) < 1e-9);
    }
    for (std::size_t i = 0; i < 12; ++i) {
        if (!v->results()[i]) continue;
        const study::CaseResult lone = study::runCase(v->sweep().paramsFor(i));
        QCOMPARE(v->kpiOf(i), metricValue(lone.metrics, "bit_pp_kN"));
    }
    // a log-spaced sweep is drawn on a log axis: the geometric mean of two neighbouring
    // values sits halfway between them
    ChartWidget* chart = v->lineChart();
    QVERIFY(chart->timeAxisLog());
    const double v0 = std::stod(v->sweep().axes[0].text(0)), v1 = std::stod(v->sweep().axes[0].text(1));
    const double x0 = chart->xOfTime(v0), x1 = chart->xOfTime(v1), xm = chart->xOfTime(std::sqrt(v0 * v1));
    QVERIFY2(x1 - x0 > 5.0, qPrintable(QStringLiteral("%1 %2").arg(x0).arg(x1)));
    QVERIFY2(std::abs(xm - 0.5 * (x0 + x1)) < 0.5, qPrintable(QStringLiteral("%1 %2 %3").arg(x0).arg(xm).arg(x1)));
    // the partial CSV holds the finished cases only
    QCOMPARE(v->csvText().count(QLatin1Char('\n')), static_cast<qsizetype>(n + 1));
    // a 1-D sweep of k6 (not a sea key) loads a case as a new lane
    std::size_t first = 0;
    while (!v->results()[first]) ++first;
    QVERIFY(v->loadCase(first));
    QVERIFY(waitUntil([&] {
        return w->controller().laneCount() == 2 &&
               w->controller().params(1) == onTheSeaOf(v->sweep().paramsFor(first), w->controller().params(0));
    }));
    // every lane in use: the Sweep tab says so in its status line, and only there (no message
    // box, no window error on top of it)
    w->duplicateLaneA();
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 3; }));
    QVERIFY(!v->loadCase(first));
    QVERIFY2(v->statusText().contains(QStringLiteral("not loaded")), qPrintable(v->statusText()));
    QVERIFY2(w->lastError().isEmpty(), qPrintable(w->lastError()));
}

void UiStudyTest::operabilityTablesEqualTheCli() {
    auto w = makeWindow(QSize(1600, 1000), false);
    // A3 and I1: the same rig and formation without and with the impedance sub
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(w->addLane(QStringLiteral("I1")));
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 2; }));
    OperabilityView* v = operabilityOf(*w);
    QVERIFY(v != nullptr);
    w->centralTabs()->setCurrentWidget(v);
    const bool docs = !qEnvironmentVariableIsEmpty("HEAVELAB_DOCS_DIR");
    const QString hs = docs ? QStringLiteral("0.5,1,1.5,2") : QStringLiteral("0.8:1.6:3");
    const QString tp = docs ? QStringLiteral("6,8,10,12") : QStringLiteral("8:12:3");
    const std::size_t nHs = docs ? 4 : 3, nTp = docs ? 4 : 3;
    const char* crit = "bit_pp_kN<=10";  // within +-5 kN of the weight on bit
    const int seeds = 2;
    const double tEnd = docs ? 300 : 120;
    v->setRequest(hs, tp, seeds, QLatin1String(crit), tEnd);
    QElapsedTimer clock;
    clock.start();
    QVERIFY(v->start());
    QVERIFY(waitUntil([&] { return !v->running(); }, 300000));
    qInfo("operability %zu x %zu x %d seeds x 2 lanes, t_end %g s: %.2f s in the GUI", nHs, nTp, seeds, tEnd,
          static_cast<double>(clock.nsecsElapsed()) * 1e-9);
    QCOMPARE(v->studyCount(), 2);
    // on every core, as the CLI's default -j 0
    const int cores = std::max(1, QThread::idealThreadCount());
    QVERIFY2(v->statusText().endsWith(QStringLiteral(" on %1 %2.").arg(cores).arg(cores == 1 ? "job" : "jobs")),
             qPrintable(v->statusText()));
    if (docs) {  // the README's picture only (the CLI comparison runs in the normal test)
        w->resize(1500, 640);
        QTest::qWait(200);
        const QString png = QDir(qEnvironmentVariable("HEAVELAB_DOCS_DIR")).filePath(QStringLiteral("operability.png"));
        QCOMPARE(v->exportPng(png), QString());
        return;
    }
    QTemporaryDir dir;
    const QString laneB = dir.filePath(QStringLiteral("laneB.json"));
    QVERIFY(w->saveLaneScenario(1, laneB));
    const QStringList source[2] = {{QStringLiteral("--preset"), QStringLiteral("A3")}, {QStringLiteral("--scenario"), laneB}};
    int passes[2] = {0, 0};
    for (int lane = 0; lane < 2; ++lane) {
        const QString csv = dir.filePath(QStringLiteral("op%1.csv").arg(lane));
        const Cli cli = runCli(QStringList{QStringLiteral("operability")} + source[lane] +
                               QStringList{QStringLiteral("--hs"), hs, QStringLiteral("--tp"), tp, QStringLiteral("--seeds"),
                                           QString::number(seeds), QStringLiteral("--criterion"), QLatin1String(crit),
                                           QStringLiteral("--t-end"), QString::number(tEnd), QStringLiteral("--out"), csv});
        QVERIFY2(cli.code == 0, qPrintable(cli.out));
        // CSV: the same study identity and rows
        QCOMPARE(v->csvText(lane), QString::fromUtf8(readAll(csv)));
        // the per-cell table: Hs, Tp, seeds, mean, worst, spread, PASS/FAIL
        static const QRegularExpression row(
            QStringLiteral("^\\s*([0-9.]+)\\s+([0-9.]+)\\s+(\\d+)\\s+(\\S+)\\s+(\\S+)\\s+\\S+\\s+(PASS|FAIL)"), QRegularExpression::MultilineOption);
        const auto cells = v->cells(lane);
        QCOMPARE(cells.size(), nHs * nTp);
        std::size_t k = 0;
        for (auto it = row.globalMatch(cli.out); it.hasNext(); ++k) {
            const auto m = it.next();
            QVERIFY(k < cells.size());
            const study::CellSummary& c = cells[k];
            QCOMPARE(m.captured(1).toDouble(), c.hs);
            QCOMPARE(m.captured(2).toDouble(), c.tp);
            QCOMPARE(m.captured(3).toULongLong(), static_cast<qulonglong>(c.seeds));
            QCOMPARE(m.captured(4), g4(*c.mean));
            QCOMPARE(m.captured(5), g4(*c.worst));
            QCOMPARE(m.captured(6) == QLatin1String("PASS"), c.pass);
            passes[lane] += c.pass ? 1 : 0;
            // the table cell: rows Hs, columns Tp, "PASS mean / worst", green when it passes
            const int r = static_cast<int>(k / nTp), col = static_cast<int>(k % nTp);
            const QTableWidgetItem* item = v->table(lane)->item(r, col);
            QCOMPARE(item->text(), QStringLiteral("%1\n%2 / %3").arg(c.pass ? QStringLiteral("PASS") : QStringLiteral("FAIL"),
                                                                    g4(*c.mean), g4(*c.worst)));
            const QColor bg = item->background().color();
            QVERIFY2(c.pass ? bg.green() > bg.red() || bg.red() > 200 : bg.red() > bg.green(), qPrintable(bg.name()));
            QCOMPARE(bg, OperabilityView::marginColor(c, v->study(lane).criterion));
        }
        QCOMPARE(k, nHs * nTp);
    }
    qInfo("cells passing %s: lane A (A3, no sub) %d of %zu, lane B (I1, sub) %d of %zu", crit, passes[0], nHs * nTp,
          passes[1], nHs * nTp);
    // the report has both lanes' grids: PASS / FAIL and the worst KPI per cell, the pass count
    {
        const std::vector<LaneKpis> none(2, LaneKpis{{}, QStringLiteral("not run here")});
        const QString report = buildRunReport(*w, reportLanes(*w), none).plainText();
        const QString section = report.mid(report.indexOf(QStringLiteral("\nOperability\n")));
        QVERIFY(report.contains(QStringLiteral("\nOperability\n")));
        for (int lane = 0; lane < 2; ++lane) {
            QVERIFY2(section.contains(QStringLiteral("Lane %1: Bit load peak-to-peak \u2264 10.00 kN, worst of 2 seeds per cell; "
                                                     "%2 of %3 cells pass")
                                          .arg(QChar(u'A' + lane)).arg(passes[lane]).arg(nHs * nTp)),
                     qPrintable(section.left(600)));
            const study::CellSummary& c = v->cells(lane).front();
            QVERIFY(section.contains(QStringLiteral("%1 %2").arg(c.pass ? QStringLiteral("PASS") : QStringLiteral("FAIL"),
                                                               significantText(*c.worst, 4))));
        }
    }
    // double-clicking a cell puts every lane on its sea: lane A takes the cell's parameters
    const study::StudyCase c = v->study(0).at((2 * nTp + 1) * seeds);  // row 2, column 1, seed j = 0
    const Params want = v->study(0).paramsFor(c);
    QCOMPARE(c.hs, v->study(0).hs[2]);
    QCOMPARE(c.tp, v->study(0).tp[1]);
    QCOMPARE(c.seed, v->study(0).baseSeed());
    QVERIFY(v->loadCell(1, 2, 1));
    QVERIFY(waitUntil([&] { return w->controller().params(0) == want; }));
    QCOMPARE(w->controller().params(0)[P::Hs], c.hs);
    QCOMPARE(w->controller().params(0)[P::Tp], c.tp);
    QVERIFY(waitUntil([&] { return w->controller().params(1)[P::Hs] == c.hs && w->controller().params(1)[P::Tp] == c.tp; }));
    QCOMPARE(w->controller().params(1)[P::sub_on], 1.0);  // lane B is still the sub
}

namespace {

// A standalone view on J1 with short runs (20 s judged after 20 s).
std::unique_ptr<OperabilityView> shortJ1View() {
    OperabilityView::Source src;
    src.laneCount = [] { return 1; };
    src.laneScenario = [](int) {
        Scenario sc = presetById("J1");
        sc.params.set(P::t_win0, 20);
        sc.params.set(P::t_end, 40);
        return sc;
    };
    auto v = std::make_unique<OperabilityView>(src);
    v->setJobs(2);
    v->resize(1000, 600);
    v->show();
    return v;
}

}  // namespace

void UiStudyTest::operabilityCellsShowVerdictAndKeepTheirColourWhenSelected() {
    auto v = shortJ1View();
    // 0.4 + 2 x 0.4 = 1.2000000000000002: shown as 1.2
    v->setRequest(QStringLiteral("0.4:1.2:3"), QStringLiteral("10"), 1, QStringLiteral("bit_pp_kN<=10"));
    QVERIFY(v->start());
    QVERIFY(waitUntil([&] { return !v->running(); }, 120000));
    QTableWidget* t = v->table(0);
    QCOMPARE(t->verticalHeaderItem(2)->text(), QStringLiteral("1.2"));
    const auto cells = v->cells(0);
    QCOMPARE(cells.size(), std::size_t{3});
    for (int r = 0; r < 3; ++r) {
        const QTableWidgetItem* item = t->item(r, 0);
        QVERIFY2(item->text().startsWith(cells[static_cast<std::size_t>(r)].pass ? QStringLiteral("PASS\n") : QStringLiteral("FAIL\n")),
                 qPrintable(item->text()));
        QVERIFY2(!item->toolTip().contains(QStringLiteral("0000")), qPrintable(item->toolTip()));
    }
    QVERIFY(t->item(2, 0)->toolTip().startsWith(QStringLiteral("Hs 1.2 m, Tp 10 s")));
    // the selected cell keeps its colour (a frame marks it), on screen and in the PNG export
    t->setCurrentCell(1, 0);
    QVERIFY(t->item(1, 0)->isSelected());
    QTest::qWait(50);
    const QColor want = OperabilityView::marginColor(cells[1], v->study(0).criterion);
    const QRect rect = t->visualItemRect(t->item(1, 0));
    const QImage shot = t->viewport()->grab().toImage();
    const QPoint inside(rect.left() + 8, rect.top() + 5);  // inside the frame, off the centred text
    QCOMPARE(shot.pixelColor(inside).name(), want.name());
    const QColor frame = shot.pixelColor(rect.left() + 1, rect.center().y());
    QVERIFY2(frame.lightness() < 60, qPrintable(frame.name()));
    // the legend says what a double-click does
    bool legend = false;
    for (const QLabel* l : v->findChildren<QLabel*>())
        legend = legend || l->text().contains(QStringLiteral("Double-click a cell to put every lane on that sea"));
    QVERIFY(legend);
}

void UiStudyTest::operabilityScatterShowsEachLanesFraction() {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("site.csv"));
    {
        QFile f(file);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("# two sea states, 1 in 4 and 3 in 4\nHs\\Tp,8,10\n0.4,1,0\n1.6,0,3\n");
    }
    auto v = shortJ1View();
    v->setRequest(QString(), QString(), 1, QStringLiteral("bit_pp_kN<=10"));
    v->setScatterFile(file);
    QVERIFY2(v->start(), qPrintable(v->lastError()));
    QVERIFY(waitUntil([&] { return !v->running(); }, 120000));
    const auto cells = v->cells(0);
    QCOMPARE(cells.size(), std::size_t{2});  // the cells of p = 0 do not run
    QCOMPARE(cells[0].hs, 0.4);
    QCOMPARE(cells[1].tp, 10.0);
    const double f = (cells[0].pass ? 0.25 : 0.0) + (cells[1].pass ? 0.75 : 0.0);
    QCOMPARE(v->fraction(0).fraction, f);
    QVERIFY(v->fraction(0).exact());
    const QString text = QStringLiteral("Operable %1 % of the time: %2 days a year")
                             .arg(QString::number(100 * f, 'f', 1), QString::number(f * 365.25, 'f', 1));
    QCOMPARE(v->fractionText(0), text);
    bool shown = false;
    for (const QLabel* l : v->findChildren<QLabel*>()) shown = shown || (l->isVisible() && l->text() == text);
    QVERIFY(shown);
    QCOMPARE(v->table(0)->item(0, 1)->text(), QStringLiteral("p 0\nnot run"));
    // the report's grid puts each cell where its (Hs, Tp) is, the cells not run as a dash, and
    // states the fraction
    ReportDocument doc(QStringLiteral("t"));
    addOperabilitySection(doc, v.get(), {v->scenario(0)});
    const QStringList lines = doc.plainText().split(QLatin1Char('\n'));
    const auto rowOf = [&](const QString& hs) {
        for (const QString& l : lines)
            if (l.startsWith(hs + QLatin1Char('\t'))) return l.split(QLatin1Char('\t'));
        return QStringList();
    };
    const auto verdict = [](const study::CellSummary& c) { return c.pass ? QStringLiteral("PASS") : QStringLiteral("FAIL"); };
    const QStringList low = rowOf(QStringLiteral("0.4000")), high = rowOf(QStringLiteral("1.600"));
    QCOMPARE(low.size(), 3);
    QCOMPARE(high.size(), 3);
    QVERIFY2(low[1].startsWith(verdict(cells[0])) && low[2] == QStringLiteral("\u2013"), qPrintable(low.join(QLatin1Char('|'))));
    QVERIFY2(high[1] == QStringLiteral("\u2013") && high[2].startsWith(verdict(cells[1])), qPrintable(high.join(QLatin1Char('|'))));
    QVERIFY2(doc.plainText().contains(QStringLiteral("Lane A: operable fraction %1 (").arg(significantText(f, 4))),
             qPrintable(doc.plainText()));
}

void UiStudyTest::heatMapLabelsAreRoundAndNeverTouch() {
    HeatMap hm;
    hm.resize(420, 300);
    QStringList x, y{QStringLiteral("0.4"), QStringLiteral("0.8"), QStringLiteral("1.2000000000000002")};
    for (int i = 0; i < 30; ++i) x << QString::number(1e6 * std::pow(4.0, i / 29.0), 'g', 17);
    hm.setAxes(QStringLiteral("k6 [N/m]"), x, QStringLiteral("Hs [m]"), y);
    std::vector<double> values;
    for (int i = 0; i < 90; ++i) values.push_back(12.3456789 + i);
    hm.setValues(values);
    QCOMPARE(HeatMap::displayLabel(QStringLiteral("5792.09318664975")), QStringLiteral("5792"));
    QCOMPARE(HeatMap::displayLabel(x[0]), QStringLiteral("1e6"));
    QCOMPARE(HeatMap::displayLabel(x[1]), QStringLiteral("1.049e6"));
    // the labels shown never overlap: a step of columns is wider than the widest label
    QFont f = hm.font();
    f.setPointSizeF(8);
    const QFontMetricsF fm(f);
    double widest = 0;
    for (const QString& l : x) widest = std::max(widest, fm.horizontalAdvance(HeatMap::displayLabel(l)));
    const double cell = hm.cellRect(0, 1).left() - hm.cellRect(0, 0).left();
    QVERIFY2(hm.xLabelStep() * cell >= widest, qPrintable(QStringLiteral("%1 x %2 < %3").arg(hm.xLabelStep()).arg(cell).arg(widest)));
    QVERIFY(hm.xLabelStep() > 1);
    // the y labels fit left of the grid, right of the y title
    QVERIFY(hm.cellRect(0, 0).left() >= 20 + fm.horizontalAdvance(QStringLiteral("1.2")));
    // hover at display precision
    QCOMPARE(hm.hoverText(2, 0), QStringLiteral("Hs [m] = 1.2\nk6 [N/m] = 1e6\n = 72.35"));
}

// The report has study results only for what the lanes run now: once another preset is loaded,
// the sweep and the operability grid of the earlier one are left out, and the report says what
// they were run on and why they are not shown.
void UiStudyTest::reportLeavesOutStudiesOfAnEarlierScenario() {
    auto w = makeWindow(QSize(1600, 1000), false);
    QVERIFY(loadAndWait(*w, "A3"));
    OperabilityView* op = operabilityOf(*w);
    SweepView* sw = sweepOf(*w);
    QVERIFY(op != nullptr && sw != nullptr);
    op->setRequest(QStringLiteral("1"), QStringLiteral("8"), 1, QStringLiteral("bit_pp_kN<=10"), 30);
    QVERIFY(op->start());
    QVERIFY(waitUntil([&] { return !op->running(); }, 120000));
    sw->setAxes({QStringLiteral("k6"), 1.2e6, 2.4e6, 2, false});
    QVERIFY(sw->start());
    QVERIFY(waitUntil([&] { return !sw->running(); }, 120000));
    const std::vector<LaneKpis> none(1, LaneKpis{{}, QStringLiteral("not run here")});
    const QString grid = QStringLiteral("Lane A: Bit load peak-to-peak \u2264 10.00 kN, worst of 1 seed per cell");
    const QString sweepLine = QStringLiteral("On lane A's scenario: k6 [N/m], 2 values");
    QString report = buildRunReport(*w, reportLanes(*w), none).plainText();
    QVERIFY2(report.contains(grid) && report.contains(sweepLine), qPrintable(report));
    QVERIFY(!report.contains(QStringLiteral("Not shown")));

    QVERIFY(loadAndWait(*w, "A1"));
    report = buildRunReport(*w, reportLanes(*w), none).plainText();
    const QString a3 = QStringLiteral("A3 (%1)").arg(QString::fromStdString(presetById("A3").title));
    const QString a1 = QStringLiteral("A1 (%1)").arg(QString::fromStdString(presetById("A1").title));
    QVERIFY2(!report.contains(grid) && !report.contains(sweepLine), qPrintable(report));
    for (const QString& what : {QStringLiteral("operability study of lane A"), QStringLiteral("sweep (on lane A)")})
        QVERIFY2(report.contains(QStringLiteral("Not shown: the %1 in the window was run on %2, and it now runs %3. Run it "
                                                "again to have it in the report.")
                                     .arg(what, a3, a1)),
                 qPrintable(report));
}

// At 1280 x 800 with two lanes side by side every operability cell shows its lines whole (the
// text steps down to what the cell leaves), the legend names every colour of the scale, and one
// seed reads "1 seed".
void UiStudyTest::operabilityTablesReadWholeAt1280x800() {
    auto w = makeWindow(QSize(1280, 800), false);
    QVERIFY(loadAndWait(*w, "A3"));
    QVERIFY(w->addLane(QStringLiteral("I1")));
    QVERIFY(waitUntil([&] { return w->controller().laneCount() == 2; }));
    OperabilityView* v = operabilityOf(*w);
    w->centralTabs()->setCurrentWidget(v);
    v->setRequest(QStringLiteral("0.5:3:6"), QStringLiteral("6:14:5"), 1, QStringLiteral("bit_pp_kN<=10"), 20);
    QVERIFY(v->start());
    QVERIFY(waitUntil([&] { return !v->running(); }, 300000));
    QTest::qWait(100);  // the fit after the last cell's text
    QCOMPARE(v->table(0)->font(), v->table(1)->font());  // one text size side by side
    for (int lane = 0; lane < 2; ++lane) {
        const QTableWidget* t = v->table(lane);
        const QFontMetrics fm(t->font());
        for (int r = 0; r < t->rowCount(); ++r)
            for (int c = 0; c < t->columnCount(); ++c) {
                const QTableWidgetItem* item = t->item(r, c);
                const QRect cell = t->visualItemRect(item);
                const QStringList lines = item->text().split(QLatin1Char('\n'));
                QCOMPARE(lines.size(), 2);  // verdict, mean / worst
                for (const QString& line : lines)
                    QVERIFY2(fm.horizontalAdvance(line) < cell.width() && 2 * fm.height() <= cell.height(),
                             qPrintable(QStringLiteral("lane %1 cell %2,%3: \"%4\" in %5 x %6 px at %7 pt")
                                            .arg(lane).arg(r).arg(c).arg(line).arg(cell.width()).arg(cell.height())
                                            .arg(t->font().pointSizeF())));
            }
    }
    bool seed = false, legend = false;
    for (const QLabel* l : v->findChildren<QLabel*>()) {
        seed = seed || l->text().contains(QStringLiteral("mean / worst over 1 seed;"));
        legend = legend || (l->text().contains(QStringLiteral("just&nbsp;fails")) && l->text().contains(kJustFailsColor.name()));
        QVERIFY2(!l->text().contains(QStringLiteral("1 seeds")), qPrintable(l->text()));
    }
    QVERIFY(seed);
    QVERIFY(legend);
}

QTEST_MAIN(UiStudyTest)
#include "ui_study_test.moc"
