// The one-click report: the PDF of A3 + lane I1 shows, for every KPI, the number
// `heavelab-cli run` (lane A) and `heavelab-cli compare --json` (lane B) print at 4 significant
// digits in the KPI dock's unit, with B - A beside them; it reads as a report for a client (no
// number of more than 6 significant digits, "modified" lanes, changed keys compared as printed,
// the chart range, notes); its
// page count is the footers' "page i of n" and pdfinfo's; its charts are vector (pdfimages
// lists no image, the axis titles are text); it is written atomically (a failed write leaves
// the old file; the scenario file is never overwritten); the headless --report run works.
// Needs poppler-utils (pdftotext, pdfinfo, pdfimages; tools/install-deps.sh).
#include <QElapsedTimer>
#include <QFile>
#include <QSignalSpy>
#include <QTimer>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <sys/resource.h>
#include <algorithm>
#include <csignal>
#include <memory>

#include "model/run/lanes.h"
#include "model/analysis/metric_text.h"
#include "model/analysis/metrics.h"
#include "ui/session/messages.h"
#include "ui/session/report_kpi_job.h"
#include "ui/views/kpi_catalog.h"
#include "ui/views/report/report_charts.h"
#include "ui/views/report/report_document.h"
#include "ui/views/report/report_export.h"
#include "ui/views/report/run_report.h"
#include "ui_test_util.h"

using namespace heavelab;
using namespace heavelab::ui;
using namespace heavelab::ui::test;

namespace {

QString tool(const char* name) { return QStandardPaths::findExecutable(QString::fromLatin1(name)); }

QString runTool(const QString& program, const QStringList& args, int* exitCode = nullptr) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForFinished(120000)) return {};
    if (exitCode != nullptr) *exitCode = p.exitCode();
    return QString::fromUtf8(p.readAllStandardOutput());
}

// "name": value pairs of a JSON text as the CLI printed them (the value's exact characters)
std::vector<std::pair<QString, QString>> jsonNumbers(const QString& json) {
    std::vector<std::pair<QString, QString>> out;
    static const QRegularExpression re(QStringLiteral("\"([A-Za-z0-9_]+)\": (-?[0-9][0-9.eE+-]*|null)"));
    for (auto it = re.globalMatch(json); it.hasNext();) {
        const auto m = it.next();
        out.emplace_back(m.captured(1), m.captured(2));
    }
    return out;
}

// The text between the first `from` at or after `start` and the following `to`.
QString between(const QString& text, const QString& from, const QString& to, qsizetype start = 0) {
    const qsizetype a = text.indexOf(from, start);
    if (a < 0) return {};
    const qsizetype b = text.indexOf(to, a + from.size());
    return text.mid(a, b < 0 ? -1 : b - a);
}

// The cells after a KPI's name on its row of the KPI table (pdftotext -layout): the `lanes`
// lanes' values (one word each), then the rest (B - A and C - A, words of their own).
QStringList kpiRow(const QString& table, const std::string& metric, int lanes = 2) {
    const QRegularExpression row(QStringLiteral("(^|\\n)\\s*%1 +([^\\n]*)").arg(QRegularExpression::escape(kpiTitle(metric))));
    const auto m = row.match(table);
    if (!m.hasMatch()) return {};
    QStringList words = m.captured(2).trimmed().split(QRegularExpression(QStringLiteral("\\s+")));
    QStringList cells = words.mid(0, lanes);
    if (words.size() > lanes) cells << words.mid(lanes).join(QLatin1Char(' '));
    return cells;
}

// Significant digits of a number's text: "60.00" 4, "0.01235" 4, "1400" 2, "-1.2000000000000002" 17.
int significantDigits(QString t) {
    t.remove(QRegularExpression(QStringLiteral("[eE][-+]?[0-9]+$"))).remove(QLatin1Char('-')).remove(QLatin1Char('+'));
    const bool point = t.contains(QLatin1Char('.'));
    t.remove(QLatin1Char('.'));
    while (t.startsWith(QLatin1Char('0'))) t.remove(0, 1);
    if (!point)
        while (t.endsWith(QLatin1Char('0'))) t.chop(1);
    return static_cast<int>(t.size());
}

// shown is the CLI's value (JSON text) in the KPI's display unit at 4 significant digits (a
// count: the whole number), or "0" / the dash for zero / no value.
bool shownAs(const QString& shown, double want, bool count) {
    if (std::isnan(want)) return shown == QStringLiteral("\u2013");
    if (want == 0.0) return shown == QStringLiteral("0");
    bool ok = false;
    const double got = shown.toDouble(&ok);
    if (!ok) return false;
    if (count) return got == std::round(want) && !shown.contains(QLatin1Char('.'));
    // at most half a unit of the 4th digit off, and 4 digits written (trailing zeros kept)
    const double unit = std::pow(10.0, std::floor(std::log10(std::abs(want))) - 3);
    QString digits = shown;
    digits.remove(QLatin1Char('-')).remove(QLatin1Char('.'));
    while (digits.startsWith(QLatin1Char('0'))) digits.remove(0, 1);
    return std::abs(got - want) <= 0.5 * unit * (1 + 1e-9) + 1e-12 && (digits.size() == 4 || std::abs(want) >= 1e4);
}

double jsonValue(const QString& text) { return text == QStringLiteral("null") ? std::nan("") : text.toDouble(); }

// Every KPI of cli (name, JSON value) is in column `col` of the report's KPI table as shownAs says.
QString kpisShown(const QString& table, const std::vector<std::pair<QString, QString>>& cli, int col) {
    for (const auto& [name, value] : cli) {
        const KpiDef* def = findKpi(name.toStdString());
        if (def == nullptr) return QStringLiteral("%1 is not in the KPI table").arg(name);
        const QStringList cells = kpiRow(table, def->metric);
        const double want = jsonValue(value) * def->factor;
        if (cells.size() <= col || !shownAs(cells[col], want, def->decimals == 0))
            return QStringLiteral("%1: the CLI's %2 shown as '%3'").arg(name, value, cells.join(QStringLiteral(" | ")));
    }
    return {};
}

// The report's KPI table: from the "KPIs" heading to the next section.
QString kpiTable(const QString& text) {
    const auto m = QRegularExpression(QStringLiteral("\\n\\s*KPIs\\s*\\n")).match(text);
    return m.hasMatch() ? between(text, m.captured(0), QStringLiteral("Frequency response"), m.capturedStart()) : QString();
}

bool twoLanes(MainWindow& w) {
    if (!loadAndWait(w, "A3")) return false;
    if (!w.addLane(QStringLiteral("I1"))) return false;
    return waitUntil([&] {
        return w.controller().laneCount() == 2 &&
               w.controller().params(1) == onTheSeaOf(presetById("I1").params, presetById("A3").params);
    });
}

QByteArray readAll(const QString& path) {
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class UiReportTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void kpisEqualTheCliAndChartsAreVector();
    void reportReadsAsOneForAClient();
    void documentLayoutBreaksPagesAndRepeatsHeaders();
    void laneChartKeepsThePeaksAndIsVector();
    void failedWriteKeepsTheOldFileAndInputsAreRefused();
    void headlessReportFlag();
    void kpisAreComputedOffTheUiThread();
    void cancelledReportWritesNothing();
    void guiVersionIsCMakes();
};

void UiReportTest::initTestCase() {
    if (tool("pdftotext").isEmpty() || tool("pdfinfo").isEmpty() || tool("pdfimages").isEmpty())
        QFAIL("poppler-utils (pdftotext, pdfinfo, pdfimages) missing: run tools/install-deps.sh");
}

void UiReportTest::kpisEqualTheCliAndChartsAreVector() {
    auto w = makeWindow(QSize(1600, 1000), false);
    QVERIFY(twoLanes(*w));
    const double tEnd = presetById("A3").params[P::t_end];
    QVERIFY(runTo(*w, tEnd, 120000));
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("a3.pdf"));
    RunReportTimings t;
    QCOMPARE(writeRunReport(*w, pdf, &t), QString());
    qInfo("A3 + I1 report: %d pages, %lld bytes; content %.0f ms (KPI runs %.0f ms), PDF %.0f ms", t.pages,
          static_cast<long long>(t.bytes), t.buildMs, t.metricsMs, t.renderMs);

    int rc = -1;
    const QString text = runTool(tool("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")}, &rc);
    QCOMPARE(rc, 0);
    const QString cliA = runTool(QStringLiteral(HEAVELAB_CLI_PATH),
                                 {QStringLiteral("run"), QStringLiteral("--preset"), QStringLiteral("A3"), QStringLiteral("-q")}, &rc);
    QCOMPARE(rc, 0);
    const QString cliCompare = runTool(QStringLiteral(HEAVELAB_CLI_PATH),
                                       {QStringLiteral("compare"), QStringLiteral("--preset"), QStringLiteral("A3"),
                                        QStringLiteral("--with"), QStringLiteral("I1"), QStringLiteral("--json")}, &rc);
    QCOMPARE(rc, 0);
    const auto a = jsonNumbers(cliA);
    const bool subA = presetById("A3").params.flag(P::sub_on), subB = presetById("I1").params.flag(P::sub_on);
    QVERIFY(!subA && subB);  // A3 without the impedance sub, I1 with it
    QCOMPARE(static_cast<std::size_t>(a.size()), metricNames(subA).size());
    // compare --json: lane A's metrics, then lane B's (then B - A deltas, ignored)
    const auto cmp = jsonNumbers(between(cliCompare, QStringLiteral("\"lane\": \"B\""), QStringLiteral("\"differences\"")));

    // one table, lanes side by side: lane A = run --preset A3, lane B = compare's lane B
    const QString table = kpiTable(text);
    QVERIFY(!table.isEmpty());
    QVERIFY(table.contains(QStringLiteral("B \u2212 A")));
    const QString errA = kpisShown(table, a, 0), errB = kpisShown(table, cmp, 1);
    QVERIFY2(errA.isEmpty(), qPrintable(errA));
    QVERIFY2(errB.isEmpty(), qPrintable(errB));
    // B - A: the difference of the CLI's values, in the KPI's unit, or "0" where both print alike
    int diffs = 0;
    for (const auto& [name, value] : a) {
        const KpiDef* def = findKpi(name.toStdString());
        const auto b = std::find_if(cmp.begin(), cmp.end(), [&](const auto& kv) { return kv.first == name; });
        if (b == cmp.end() || value == QStringLiteral("null") || b->second == QStringLiteral("null")) continue;
        const QStringList cells = kpiRow(table, def->metric);
        QVERIFY(cells.size() == 3);
        const double d = (jsonValue(b->second) - jsonValue(value)) * def->factor;
        const QString first = cells[2].section(QLatin1Char(' '), 0, 0);
        QVERIFY2(first == QStringLiteral("0") ? std::abs(d) < 1e-3 * std::max(1.0, std::abs(jsonValue(value) * def->factor))
                                              : shownAs(QString(first).remove(QLatin1Char('+')), d, def->decimals == 0),
                 qPrintable(QStringLiteral("%1: B - A = %2 shown as '%3'").arg(name).arg(d).arg(cells[2])));
        ++diffs;
    }
    QVERIFY(diffs >= 15);

    // page count: pdfinfo, the writer and the footers agree
    const QString info = runTool(tool("pdfinfo"), {pdf});
    const auto pages = QRegularExpression(QStringLiteral("Pages:\\s+(\\d+)")).match(info);
    QVERIFY(pages.hasMatch());
    QCOMPARE(pages.captured(1).toInt(), t.pages);
    QVERIFY(text.contains(QStringLiteral("page %1 of %1").arg(t.pages)));
    QVERIFY(!text.contains(QStringLiteral("page %1 of").arg(t.pages + 1)));
    QVERIFY(t.pages >= 4 && t.pages <= 8);
    // vector charts: no image at all in the file, and the charts' axis titles are text
    const QString images = runTool(tool("pdfimages"), {QStringLiteral("-list"), pdf});
    QCOMPARE(images.trimmed().split(QLatin1Char('\n')).size(), 2);  // the two header lines only
    QVERIFY(!readAll(pdf).contains("/Subtype /Image"));
    QVERIFY(text.contains(QStringLiteral("Force [kN]")));
    QVERIFY(text.contains(QStringLiteral("Phase [")));
    // title page facts
    QVERIFY(text.contains(QStringLiteral("HeaveLab version")));
    QVERIFY(text.contains(QStringLiteral("Git revision")));
    // the full parameter table: every key
    const QString params = text.mid(text.lastIndexOf(QStringLiteral("Parameters")));
    for (const ParamSpec& s : paramTable())
        QVERIFY2(QRegularExpression(QStringLiteral("(^|\\n)\\s*%1\\s").arg(QRegularExpression::escape(QString::fromLatin1(s.key.data(), static_cast<qsizetype>(s.key.size())))))
                     .match(params).hasMatch(),
                 s.key.data());
}

void UiReportTest::reportReadsAsOneForAClient() {
    // A3 with k6 edited and Hs one rounding step off its default (a slider round trip), + I1
    auto w = makeWindow(QSize(1280, 800), false);
    QVERIFY(twoLanes(*w));
    const double hs = std::nextafter(1.2, 2.0);  // 1.2000000000000002
    QCOMPARE(qstr(formatValue(hs)), QStringLiteral("1.2000000000000002"));
    w->controller().postEdit(0, P::Hs, hs);
    w->controller().postEdit(0, P::k6, 3e6);
    QVERIFY(waitUntil([&] { return w->controller().params(0)[P::k6] == 3e6 && w->controller().params(0)[P::Hs] == hs; }));
    QVERIFY(runTo(*w, 130.0, 120000));
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("client.pdf"));
    ReportOptions options;
    options.notes = QStringLiteral("Rig survey, December.\n\nThe second lane has the impedance sub.");
    QCOMPARE(writeRunReport(*w, pdf, nullptr, options), QString());
    int rc = -1;
    const QString text = runTool(tool("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")}, &rc);
    QCOMPARE(rc, 0);

    // no number with more than 6 significant digits (the git revision is hex, not a number)
    static const QRegularExpression number(QStringLiteral("(?<![\\w.])[-+]?[0-9]+(\\.[0-9]+)?([eE][-+]?[0-9]+)?"));
    int numbers = 0;
    for (const QString& line : text.split(QLatin1Char('\n'))) {
        if (line.contains(QStringLiteral("revision"))) continue;
        for (auto it = number.globalMatch(line); it.hasNext();) {
            const QString n = it.next().captured(0);
            QVERIFY2(significantDigits(n) <= 6, qPrintable(QStringLiteral("'%1' in: %2").arg(n, line.trimmed())));
            ++numbers;
        }
    }
    QVERIFY(numbers > 300);
    QVERIFY(!text.contains(QStringLiteral("1.2000000000000002")));
    // lane A is called modified (k6), in the title and the lanes; two lanes are two lanes
    QVERIFY(text.contains(QStringLiteral("HeaveLab run report \u2014 A3 (modified)")));
    QVERIFY(!text.contains(QStringLiteral("(preset)")));
    QVERIFY(!text.contains(QStringLiteral("Lanes B and C")));
    QVERIFY(text.contains(QStringLiteral("Lane B runs on lane A's sea")));
    QVERIFY(!text.contains(QStringLiteral("I1 (modified)")));  // lane B on A's sea is not modified
    // changed keys compared as printed: k6 listed, Hs (prints as its default 1.2) not
    const QString changedA = between(text, QStringLiteral("Lane A (A3 (modified))"), QStringLiteral("Lane B (I1)"),
                                     text.indexOf(QStringLiteral("Changed against the defaults")));
    QVERIFY(!changedA.isEmpty());
    QVERIFY(QRegularExpression(QStringLiteral("\\n\\s*k6\\s+3e\\+06\\s+1\\.2e\\+06\\s+N/m")).match(changedA).hasMatch());
    QVERIFY(!QRegularExpression(QStringLiteral("\\n\\s*Hs\\s")).match(changedA).hasMatch());
    // the B - A column with its unit and %, KPI names as in the window
    const QString table = kpiTable(text);
    QVERIFY(table.contains(QStringLiteral("B \u2212 A")));
    const QStringList pp = kpiRow(table, "bit_pp_kN");
    QCOMPARE(pp.size(), 3);
    QVERIFY2(QRegularExpression(QStringLiteral("^[-+][0-9.]+ kN \\([-+][0-9.]+ %\\)$")).match(pp[2]).hasMatch(), qPrintable(pp[2]));
    QVERIFY(!table.contains(QStringLiteral("bit_pp_kN")));
    // the charts: by default the metric window, within what was recorded (t_win0 = 100 s .. 130 s)
    QVERIFY(text.contains(QStringLiteral("The live charts, 100.0 \u2013 130.0 s (A solid, B dashed)")));
    QVERIFY(!text.contains(QStringLiteral("C dotted")));            // two lanes
    QVERIFY(!text.contains(QStringLiteral("timed events")));        // A3 has none
    QVERIFY(!text.contains(QStringLiteral("I1: I1")));              // the title names its preset once
    // the notes block, paragraph by paragraph
    const qsizetype notes = text.indexOf(QStringLiteral("Notes"));
    QVERIFY(notes > 0);
    QVERIFY(text.indexOf(QStringLiteral("Rig survey, December.")) > notes);
    QVERIFY(text.indexOf(QStringLiteral("The second lane has the impedance sub.")) > notes);

    // a chosen chart range is the range shown, its time ticks spaced for it (the live view shows
    // 60 s): at most 11 labels, at equal round steps, under the last chart
    options.chartFrom = 0;
    options.chartTo = 130;
    QCOMPARE(writeRunReport(*w, pdf, nullptr, options), QString());
    const QString whole = runTool(tool("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    QVERIFY(whole.contains(QStringLiteral("The live charts, 0 \u2013 130.0 s")));
    const QStringList lines = whole.split(QLatin1Char('\n'));
    const qsizetype axis = lines.indexOf(QRegularExpression(QStringLiteral("^\\s*Simulated time t \\[s\\]\\s*$")));
    QVERIFY(axis > 0);
    const QStringList ticks = lines[axis - 1].trimmed().split(QRegularExpression(QStringLiteral("\\s+")));
    QVERIFY2(ticks.size() >= 3 && ticks.size() <= 11, qPrintable(lines[axis - 1]));
    const double step = ticks[1].toDouble() - ticks[0].toDouble();
    for (qsizetype i = 1; i < ticks.size(); ++i)
        QVERIFY2(ticks[i].toDouble() - ticks[i - 1].toDouble() == step, qPrintable(lines[axis - 1]));
    QVERIFY2(step >= 13.0, qPrintable(lines[axis - 1]));
}

void UiReportTest::documentLayoutBreaksPagesAndRepeatsHeaders() {
    // 200 rows of ~4.5 mm cannot fit one A4 body (267 mm): the table breaks and repeats its
    // header on every page
    ReportDocument doc(QStringLiteral("Layout"));
    std::vector<QStringList> rows;
    for (int i = 0; i < 200; ++i) rows.push_back({QStringLiteral("row%1").arg(i), QString::number(i * 1.5)});
    doc.addTable({QStringLiteral("nameheader"), QStringLiteral("valueheader")}, rows);
    doc.addPageBreak();
    doc.addParagraph(QStringLiteral("after the break"));
    const auto r = doc.renderPdf();
    QCOMPARE(r.error, QString());
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("l.pdf"));
    QCOMPARE(writeReportPdf(doc, pdf), QString());
    const QString text = runTool(tool("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    const int headers = static_cast<int>(text.count(QStringLiteral("nameheader")));
    QVERIFY2(r.pages >= 4, qPrintable(QString::number(r.pages)));
    QCOMPARE(headers, r.pages - 1);  // every table page; the last page holds only the paragraph
    const QStringList pagesText = text.split(QLatin1Char('\f'));
    QVERIFY(pagesText.value(r.pages - 1).contains(QStringLiteral("after the break")));
    QVERIFY(!pagesText.value(r.pages - 2).contains(QStringLiteral("after the break")));
    for (int i = 0; i < 200; ++i) QVERIFY(text.contains(QStringLiteral("row%1 ").arg(i)));
    QVERIFY(doc.plainText().contains(QStringLiteral("row199\t298.5")));
}

void UiReportTest::laneChartKeepsThePeaksAndIsVector() {
    // the debrief's building block: signals of two lanes over a window, from the run record
    auto w = makeWindow(QSize(1600, 1000), false);
    QVERIFY(twoLanes(*w));
    QVERIFY(runTo(*w, 60.0));
    const RunStore& a = w->controller().runStore(0);
    const RunStore& b = w->controller().runStore(1);
    const TimeChartSpec spec = timeChartOfStores({&a, &b}, {Sig::bit_load, Sig::stroke}, 20.0, 40.0);
    QCOMPARE(spec.lines.size(), std::size_t{4});      // 2 signals x 2 lanes
    QCOMPARE(spec.lines[0].axis, 0);                   // force on the left
    QCOMPARE(spec.lines[1].axis, 1);                   // length on the right
    QCOMPARE(spec.lines[2].style, Qt::DashLine);       // lane B dashed
    QVERIFY(spec.yTitle[0].contains(QStringLiteral("kN")));
    // min/max decimation keeps lane A's bit-load extremes of [20, 40] s exactly (kN)
    double lo = 1e300, hi = -1e300;
    for (long k = a.lowerBound(20.0); k < a.rows() && a.time(k) <= 40.0; ++k) {
        lo = std::min(lo, static_cast<double>(a.value(k, Sig::bit_load)) * 1e-3);
        hi = std::max(hi, static_cast<double>(a.value(k, Sig::bit_load)) * 1e-3);
    }
    double plo = 1e300, phi = -1e300;
    for (const QPointF& p : spec.points[0]) {
        QVERIFY(p.x() >= 20.0 - 1e-9 && p.x() <= 40.0 + 0.01);
        plo = std::min(plo, p.y());
        phi = std::max(phi, p.y());
    }
    QCOMPARE(plo, lo);
    QCOMPARE(phi, hi);
    QVERIFY(spec.y[0].lo <= lo && spec.y[0].hi >= hi);
    ReportDocument doc(QStringLiteral("Chart"));
    doc.addChart(spec, QStringLiteral("Bit load and stroke, 20-40 s"));
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("c.pdf"));
    QCOMPARE(writeReportPdf(doc, pdf), QString());
    QCOMPARE(runTool(tool("pdfimages"), {QStringLiteral("-list"), pdf}).trimmed().split(QLatin1Char('\n')).size(), 2);
    const QString text = runTool(tool("pdftotext"), {pdf, QStringLiteral("-")});
    QVERIFY(text.contains(spec.yTitle[0]));
    QVERIFY(text.contains(spec.yTitle[1]));
}

void UiReportTest::failedWriteKeepsTheOldFileAndInputsAreRefused() {
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("old.pdf"));
    {
        QFile f(pdf);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("old report");
    }
    ReportDocument doc(QStringLiteral("Big"));
    for (int i = 0; i < 50; ++i) doc.addParagraph(QStringLiteral("paragraph %1 with some words in it").arg(i));
    // a file-size limit makes the temporary file's write fail (also as root); the old file stays
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    QCOMPARE(getrlimit(RLIMIT_FSIZE, &old), 0);
    rlimit small = old;
    small.rlim_cur = 2000;
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
    const QString err = writeReportPdf(doc, pdf);
    QCOMPARE(setrlimit(RLIMIT_FSIZE, &old), 0);
    QVERIFY2(!err.isEmpty(), "a write beyond the size limit must fail");
    QVERIFY2(err.contains(QStringLiteral("old.pdf")), qPrintable(err));
    QCOMPARE(readAll(pdf), QByteArray("old report"));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).size(), 1);  // no temporary left
    // and without the limit it is replaced whole
    QCOMPARE(writeReportPdf(doc, pdf), QString());
    QVERIFY(readAll(pdf).startsWith("%PDF-"));

    // the scenario file the window has open is an input: never overwritten by the report
    auto w = makeWindow(QSize(1200, 800), false);
    QVERIFY(loadAndWait(*w, "A1"));
    const QString scen = dir.filePath(QStringLiteral("a1.json"));
    QVERIFY(w->saveScenario(scen));
    const QByteArray before = readAll(scen);
    QVERIFY(!w->exportReport(scen));
    QVERIFY2(w->lastError().contains(QStringLiteral("input")), qPrintable(w->lastError()));
    QCOMPARE(readAll(scen), before);
}

void UiReportTest::headlessReportFlag() {
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("h.pdf"));
    QProcess p;
    p.start(QStringLiteral(HEAVELAB_GUI_PATH), {QStringLiteral("--preset"), QStringLiteral("A1"), QStringLiteral("--run-for"),
                                                QStringLiteral("20"), QStringLiteral("--report"), pdf});
    QVERIFY(p.waitForFinished(120000));
    const QString out = QString::fromUtf8(p.readAllStandardOutput());
    QVERIFY2(p.exitCode() == 0, qPrintable(out + QString::fromUtf8(p.readAllStandardError())));
    QVERIFY2(out.contains(QStringLiteral("report ")), qPrintable(out));
    const QString text = runTool(tool("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    QVERIFY(text.contains(QStringLiteral("HeaveLab run report")));
    // the run stopped before the metric window (t_win0 = 100 s): the charts show the whole run
    QVERIFY(text.contains(QStringLiteral("The live charts, 0 \u2013 20.00 s")));
    // the KPIs are still those of run --preset A1 (to t_end)
    const auto cli = jsonNumbers(runTool(QStringLiteral(HEAVELAB_CLI_PATH),
                                         {QStringLiteral("run"), QStringLiteral("--preset"), QStringLiteral("A1"), QStringLiteral("-q")}));
    QVERIFY(!cli.empty());
    const QString err = kpisShown(kpiTable(text), cli, 0);
    QVERIFY2(err.isEmpty(), qPrintable(err));
}

void UiReportTest::kpisAreComputedOffTheUiThread() {
    // A3 + I1 to t_end twice over (about a second of model time per lane here): the UI thread's
    // event loop keeps turning meanwhile — a 5-ms timer ticks and the progress arrives in steps
    auto w = makeWindow(QSize(1600, 1000), false);
    QVERIFY(twoLanes(*w));
    QVERIFY(runTo(*w, 20.0));
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("async.pdf"));
    QSignalSpy done(w.get(), &MainWindow::reportFinished);
    std::vector<double> progress;
    int ticksDuringKpis = 0;
    qint64 longestGapMs = 0;
    QElapsedTimer sinceTick;
    QTimer ticker;
    ticker.setInterval(5);
    QObject::connect(&ticker, &QTimer::timeout, [&] {
        if (w->reportExport().running()) {
            ++ticksDuringKpis;
            longestGapMs = std::max(longestGapMs, sinceTick.elapsed());
        }
        sinceTick.restart();
    });
    QObject::connect(&w->reportExport(), &ReportExport::progress, [&](double f) { progress.push_back(f); });
    ticker.start();
    sinceTick.start();
    QElapsedTimer call;
    call.start();
    QVERIFY(w->exportReport(pdf));
    const qint64 callMs = call.elapsed();
    QVERIFY(w->reportExport().running());  // returned before the KPI runs were done
    QVERIFY(done.wait(120000));
    ticker.stop();
    QCOMPARE(done.front().at(0).toBool(), true);
    qInfo("exportReport returned in %lld ms; %d timer ticks during the KPI runs (%.0f ms), longest gap %lld ms, "
          "%zu progress reports",
          callMs, ticksDuringKpis, w->reportExport().timings().metricsMs, longestGapMs, progress.size());
    QVERIFY2(callMs < 250, qPrintable(QString::number(callMs)));
    QVERIFY(ticksDuringKpis >= 2);  // few on a loaded machine: two cores, both lanes running
    // progress: one report per 2-s chunk of each lane, rising to the whole
    QVERIFY(progress.size() >= 10);
    QVERIFY(std::is_sorted(progress.begin(), progress.end()));
    QCOMPARE(progress.back(), 1.0);
    // and the KPIs are still the CLI's (lane A)
    const QString text = runTool(tool("pdftotext"), {QStringLiteral("-layout"), pdf, QStringLiteral("-")});
    const auto cli = jsonNumbers(runTool(QStringLiteral(HEAVELAB_CLI_PATH),
                                         {QStringLiteral("run"), QStringLiteral("--preset"), QStringLiteral("A3"), QStringLiteral("-q")}));
    QVERIFY(!cli.empty());
    const QString err = kpisShown(kpiTable(text), cli, 0);
    QVERIFY2(err.isEmpty(), qPrintable(err));

    // the job alone gives the numbers of the same run made here, digit for digit
    ReportKpiJob job;
    QSignalSpy finished(&job, &ReportKpiJob::finished);
    Scenario a1 = presetById("A1");
    a1.params.set(P::t_end, 10.0);
    QVERIFY(job.start({a1}));
    QVERIFY(!job.start({a1}));  // one job at a time
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.front().at(0).toBool(), true);
    QCOMPARE(job.results().size(), std::size_t{1});
    QCOMPARE(job.results()[0].error, QString());
    const auto direct = runScenarioMetrics(a1);
    QVERIFY(direct.has_value());
    QCOMPARE(job.results()[0].metrics.size(), direct->size());
    for (std::size_t i = 0; i < direct->size(); ++i) {
        QCOMPARE(qstr(job.results()[0].metrics[i].first), qstr((*direct)[i].first));
        QCOMPARE(qstr(metricText(job.results()[0].metrics[i].second)), qstr(metricText((*direct)[i].second)));
    }
}

void UiReportTest::cancelledReportWritesNothing() {
    auto w = makeWindow(QSize(1600, 1000), false);
    QVERIFY(loadAndWait(*w, "A3"));
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("cancelled.pdf"));
    QSignalSpy done(w.get(), &MainWindow::reportFinished);
    QVERIFY(w->exportReport(pdf));
    QVERIFY(!w->exportReport(dir.filePath(QStringLiteral("second.pdf"))));  // one report at a time
    w->cancelReport();
    QVERIFY(done.wait(30000));
    QCOMPARE(done.front().at(0).toBool(), false);
    QCOMPARE(done.front().at(1).toString(), QStringLiteral("cancelled"));
    QVERIFY(!QFile::exists(pdf));
    QVERIFY(QDir(dir.path()).entryList(QDir::Files | QDir::Hidden).isEmpty());
    QVERIFY(!w->reportExport().running());
}

void UiReportTest::guiVersionIsCMakes() {
    // heavelab --version prints the same version as heavelab-cli --version (CMake's)
    int rc = -1;
    const QString cli = runTool(QStringLiteral(HEAVELAB_CLI_PATH), {QStringLiteral("--version")}, &rc).trimmed();
    QCOMPARE(rc, 0);
    const QString gui = runTool(QStringLiteral(HEAVELAB_GUI_PATH), {QStringLiteral("--version")}, &rc).trimmed();
    QCOMPARE(rc, 0);
    const auto version = QRegularExpression(QStringLiteral("^heavelab-cli (\\S+)$")).match(cli);
    QVERIFY2(version.hasMatch(), qPrintable(cli));
    QCOMPARE(gui, QStringLiteral("heavelab %1").arg(version.captured(1)));
}

QTEST_MAIN(UiReportTest)
#include "ui_report_test.moc"
