// Unit tests of the UI layer's logic (no window): min/max decimation, nice axis ranges with
// hysteresis, the bounded history ring, marker detectors, the KPI window, the edit mailbox and
// the CSV spool.
#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

#include "model/io/csv_writer.h"
#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "ui/session/edit_mailbox.h"
#include "ui/session/event_detectors.h"
#include "ui/session/kpi_window.h"
#include "ui/session/messages.h"
#include "ui/session/run_recipe.h"
#include "ui/session/run_record.h"
#include "ui/session/run_store.h"
#include "ui/views/axis_scaler.h"
#include "ui/views/charts/axis_ticks.h"
#include "ui/views/kpi_catalog.h"
#include "ui/views/report/table_widths.h"
#include "ui/views/decimator.h"
#include "cli_process.h"

using namespace heavelab;
using namespace heavelab::ui;
using heavelab::ui::test::heavelabCliCsv;

namespace {

constexpr double kDt = 0.005;

Sample synthetic(long k) {
    const double t = static_cast<double>(k) * kDt;
    Sample s;
    s.t = t;
    s.s.heave = 0.6 * std::sin(2 * std::numbers::pi * t / 10);
    s.s.stroke = s.s.heave;
    s.s.bitLoad = 60e3 + 3e3 * std::sin(2 * std::numbers::pi * 1.9 * t);
    s.s.ropeLoad = 1.25e6 + 5e3 * std::cos(2 * std::numbers::pi * 0.7 * t);
    return s;
}

double f32(double v) { return static_cast<double>(static_cast<float>(v)); }

// n synthetic samples written through a real RecordWriter and read back through a RunStore.
struct Recorded {
    QTemporaryDir dir;
    std::unique_ptr<RecordWriter> writer;
    std::unique_ptr<RunStore> store;
    explicit Recorded(long n, std::int64_t cap = kDefaultRecordCapBytes) {
        writer = std::make_unique<RecordWriter>(dir.path(), cap);
        writer->begin(1);
        for (long k = 0; k < n; ++k) writer->append(synthetic(k));
        writer->flush();
        store = std::make_unique<RunStore>(dir.path());
        SimBatch b;
        b.runId = 1;
        b.dt = kDt;
        b.firstRow = writer->firstRow();
        b.rows = writer->writtenRows();
        store->apply(b);
    }
};

Sample modelSample(long k) {
    Sample s;
    s.t = static_cast<double>(k) * kDt;
    s.s.bitLoad = 60e3 + 1e3 * std::sin(static_cast<double>(k));
    s.s.ropeLoad = 1.2e6 + 3e3 * std::cos(0.3 * static_cast<double>(k));
    s.s.stroke = 0.5 * std::sin(0.01 * static_cast<double>(k));
    s.x[0] = 0.1 * static_cast<double>(k);
    return s;
}

}  // namespace

class UiLogicTest : public QObject {
    Q_OBJECT
private slots:
    void niceRangesAreRoundAndCover();
    void axisGrowsAtOnceAndShrinksWithHysteresis();
    void timeTicksKeepTheirLabelsApartForAnySpan();
    void padRangeKeepsTheEndPointsInside();
    void significantTextHasFourDigits();
    void kpiTableNamesEveryMetric();
    void reportTablesNarrowOnlyTheWideColumns();
    void recordIsCompactExactAndRemoved();
    void recordCapDropsOnlyTheOldestHistory();
    void recipeCsvEqualsTheCliWithAndWithoutEdits();
    void messagesAreShortAndEscaped();
    void decimationKeepsEveryExtremum();
    void decimationIsRawWhenZoomedIn();
    void decimationIsStableWhileScrolling();
    void strokeReversalsOncePerExtremumDespiteChatter();
    void liftOffsFollowTheSpecDefinition();
    void kpiWindowEqualsComputeMetricsOnTheSameSamples();
    void mailboxKeepsLatestValuePerKey();
};

void UiLogicTest::niceRangesAreRoundAndCover() {
    const NiceRange r = niceRange(0.03, 0.97);
    QVERIFY(r.lo <= 0.03 && r.hi >= 0.97);
    for (double v : {r.lo / r.step, r.hi / r.step}) QCOMPARE(std::round(v), v);
    const double m = r.step / std::pow(10.0, std::floor(std::log10(r.step)));
    QVERIFY(m == 1 || m == 2 || m == 2.5 || m == 5);
    const NiceRange big = niceRange(1247.3, 1261.1);
    QVERIFY(big.lo <= 1247.3 && big.hi >= 1261.1);
    QVERIFY((big.hi - big.lo) / big.step <= 8);
    QCOMPARE(decimalsForStep(0.25), 2);
    QCOMPARE(decimalsForStep(5.0), 0);
    QCOMPARE(decimalsForStep(0.002), 3);
}

void UiLogicTest::timeTicksKeepTheirLabelsApartForAnySpan() {
    // labels of 7 px per character: "1200" is 28 px wide and needs 56 px from its neighbour
    const auto width = [](double v, int decimals) { return 7.0 * static_cast<double>(QString::number(v, 'f', decimals).size()); };
    // a 1227-s run on a 300-px chart: 200-s ticks would be 48.9 px apart (< 56), 250 s 61.1 px
    const NiceRange narrow = charts::ticksForAxis(0, 1227, 300, width);
    QCOMPARE(narrow.step, 250.0);
    // the same run on 1600 px: the finest step of at most 10 intervals, 200 s (261 px apart)
    QCOMPARE(charts::ticksForAxis(0, 1227, 1600, width).step, 200.0);
    // any span and length: neighbours at least one label width apart, ticks at 1/2/2.5/5 x 10^k
    for (double span : {0.013, 0.9, 7.0, 60.0, 1227.0, 86400.0})
        for (double px : {120.0, 300.0, 700.0, 1900.0}) {
            const double t0 = 3.7 * span;
            const NiceRange r = charts::ticksForAxis(t0, t0 + span, px, width);
            const double m = r.step / std::pow(10.0, std::floor(std::log10(r.step) + 1e-12));
            QVERIFY(std::abs(m - 1) < 1e-9 || std::abs(m - 2) < 1e-9 || std::abs(m - 2.5) < 1e-9 || std::abs(m - 5) < 1e-9);
            const int dec = decimalsForStep(r.step);
            const double gap = px * r.step / span - std::max(width(r.lo, dec), width(r.hi, dec));
            const bool oneInterval = r.step >= span;  // nothing coarser is left to try
            QVERIFY2(oneInterval || gap >= std::max(width(r.lo, dec), width(r.hi, dec)) * charts::kLabelGap - 1e-9,
                     qPrintable(QStringLiteral("span %1 on %2 px: step %3").arg(span).arg(px).arg(r.step)));
        }
}

void UiLogicTest::padRangeKeepsTheEndPointsInside() {
    double lo = 10, hi = 20;
    charts::padRange(lo, hi, false);
    QCOMPARE(lo, 9.6);
    QCOMPARE(hi, 20.4);
    lo = 1e3, hi = 1e6;  // log: 4 % of 3 decades = 0.12 decade each side
    charts::padRange(lo, hi, true);
    QVERIFY(std::abs(std::log10(lo) - 2.88) < 1e-12 && std::abs(std::log10(hi) - 6.12) < 1e-12);
    lo = hi = 5;  // one case
    charts::padRange(lo, hi, false);
    QCOMPARE(lo, 4.8);
    QCOMPARE(hi, 5.2);
}

void UiLogicTest::significantTextHasFourDigits() {
    QCOMPARE(significantText(59.99595485892685), QStringLiteral("60.00"));
    QCOMPARE(significantText(9.99996), QStringLiteral("10.00"));
    QCOMPARE(significantText(0.0123456), QStringLiteral("0.01235"));
    QCOMPARE(significantText(-1.5), QStringLiteral("-1.500"));
    QCOMPARE(significantText(123456.0), QStringLiteral("123500"));
    QCOMPARE(significantText(5792.09318664975), QStringLiteral("5792"));
    QCOMPARE(significantText(1.2000000000000002), QStringLiteral("1.200"));
    QCOMPARE(significantText(1.234e-7), QStringLiteral("1.234e-07"));
    QCOMPARE(significantText(2.5e6), QStringLiteral("2.500e+06"));
    QCOMPARE(significantText(0.0), QStringLiteral("0"));
    QCOMPARE(significantText(std::nan("")), QStringLiteral("\u2013"));
    QCOMPARE(significantText(1.0 / 3.0, 3), QStringLiteral("0.333"));
}

void UiLogicTest::kpiTableNamesEveryMetric() {
    for (const std::string& m : metricNames(true)) {
        const KpiDef* d = findKpi(m);
        QVERIFY2(d != nullptr, m.c_str());
        QVERIFY(!kpiTitle(m).contains(QLatin1Char('_')));  // a name, not the metric key
    }
    QCOMPARE(kpiTable().size(), metricNames(true).size());
    QCOMPARE(kpiTitle("bit_pp_kN"), QStringLiteral("Bit load peak-to-peak [kN]"));
    QCOMPARE(kpiTitle("liftoffs"), QStringLiteral("Bit lift-offs"));
    QCOMPARE(kpiShown("off_bottom_frac", 0.25), 25.0);  // shown in %
    // the KPI dock's rows are the table's first ones
    QCOMPARE(dockKpis().data(), kpiTable().data());
}

void UiLogicTest::reportTablesNarrowOnlyTheWideColumns() {
    std::vector<double> fits{30, 50};
    fitColumnWidths(fits, 100);  // fits: untouched
    QCOMPARE(fits, (std::vector<double>{30, 50}));
    // key 40 + value 300 in 180: the key keeps 40, the value gets the other 140
    std::vector<double> kv{40, 300};
    fitColumnWidths(kv, 180);
    QCOMPARE(kv[0], 40.0);
    QCOMPARE(kv[1], 140.0);
    // 20, 60, 100, 300 in 240: an even share is 60, so 20 and 60 stay (share then 80: 100 and
    // 300 are wide) and 100 : 300 split the remaining 160 as 40 : 120
    std::vector<double> four{20, 60, 100, 300};
    fitColumnWidths(four, 240);
    const double want[] = {20, 60, 40, 120};
    for (std::size_t i = 0; i < 4; ++i) QCOMPARE(four[i], want[i]);
}

void UiLogicTest::axisGrowsAtOnceAndShrinksWithHysteresis() {
    AxisScaler s(0.1);
    QVERIFY(s.update(-1, 1, 0.0));
    const NiceRange first = s.range();
    // growth: immediately, and the data is never outside
    QVERIFY(s.update(-1, 3, 0.1));
    QVERIFY(s.range().hi >= 3 && s.range().lo <= -1);
    // small jitter inside the range: no change at all
    QVERIFY(!s.update(-0.9, 2.9, 0.2));
    QVERIFY(!s.update(-1.0, 2.8, 0.3));
    // data shrinks to a quarter: range held for kShrinkDelay, then refitted once
    QVERIFY(!s.update(-0.5, 0.5, 1.0));
    QVERIFY(!s.update(-0.5, 0.5, 1.0 + AxisScaler::kShrinkDelay * 0.9));
    QVERIFY(s.update(-0.5, 0.5, 1.0 + AxisScaler::kShrinkDelay * 1.1));
    QVERIFY(s.range().hi - s.range().lo < first.hi - first.lo);
    QVERIFY(s.range().lo <= -0.5 && s.range().hi >= 0.5);
    // a flat signal still gets a readable span
    AxisScaler flat(0.01);
    flat.update(60, 60, 0);
    QVERIFY(flat.range().hi - flat.range().lo >= 0.01);
}

void UiLogicTest::recordIsCompactExactAndRemoved() {
    // one simulated hour at 200 Hz: every sample of every signal, at most 60 MB on disk
    const long total = 3600 * 200;
    QString dirPath;
    {
        Recorded r(total);
        dirPath = r.dir.path();
        QCOMPARE(r.store->rows(), total);
        QCOMPARE(r.store->firstRow(), 0L);
        QVERIFY2(r.writer->bytesOnDisk() <= 60'000'000, qPrintable(QString::number(r.writer->bytesOnDisk())));
        QCOMPARE(r.writer->bytesOnDisk(), static_cast<std::int64_t>(total) * kRowBytes);
        for (long k = 0; k < total; k += 9973) {
            const Sample s = synthetic(k);
            QCOMPARE(static_cast<double>(r.store->value(k, Sig::bit_load)), f32(s.s.bitLoad));
            QCOMPARE(static_cast<double>(r.store->value(k, Sig::heave)), f32(s.s.heave));
            QCOMPARE(static_cast<double>(r.store->value(k, Sig::rope_load)), f32(s.s.ropeLoad));
        }
        QCOMPARE(r.store->lastTime(), static_cast<double>(total - 1) * kDt);
        const double probe = 1234.5678;
        const long lb = r.store->lowerBound(probe);
        QVERIFY(r.store->time(lb) >= probe && r.store->time(lb - 1) < probe);
        QCOMPARE(r.store->nearest(probe + 0.0021), lb);
        QCOMPARE(r.store->row(total), nullptr);
        QCOMPARE(r.store->lowerBound(-5.0), 0L);
        r.store->clear();
        r.writer.reset();  // the writer removes its files
        QCOMPARE(QDir(dirPath).entryList(QDir::Files).size(), 0);
    }
}

void UiLogicTest::recordCapDropsOnlyTheOldestHistory() {
    // a cap of two segments: the oldest go, the newest stay readable
    Recorded r(5 * kSegmentRows + 100, 2 * kSegmentRows * kRowBytes);
    QCOMPARE(r.store->rows(), 5 * kSegmentRows + 100);
    QCOMPARE(r.store->firstRow(), 4 * kSegmentRows);
    QCOMPARE(r.store->row(4 * kSegmentRows - 1), nullptr);
    const long k = 5 * kSegmentRows + 50;
    QCOMPARE(static_cast<double>(r.store->value(k, Sig::bit_load)), f32(synthetic(k).s.bitLoad));
    QVERIFY(r.writer->bytesOnDisk() <= 2 * kSegmentRows * kRowBytes);
}

void UiLogicTest::recipeCsvEqualsTheCliWithAndWithoutEdits() {
    // no edits: byte for byte what `heavelab-cli run --csv` writes
    QTemporaryDir dir;
    Params p = presetById("A3").params;
    p.set(P::t_end, 20.0);
    const QByteArray cli = heavelabCliCsv(
        {QStringLiteral("--preset"), QStringLiteral("A3"), QStringLiteral("--t-end"), QStringLiteral("20")},
        dir.filePath(QStringLiteral("cli.csv")));
    QVERIFY2(!cli.isEmpty(), "heavelab-cli run failed");
    RunRecipe recipe{p, {}};
    recipe.initial.setRaw(P::t_end, 1e6);  // as the live worker runs it: open-ended
    const QString path = dir.filePath(QStringLiteral("run.csv"));
    std::atomic<bool> cancel{false};
    long progressCalls = 0;
    QCOMPARE(writeRecipeCsv(recipe, 4001, path, [&](long, long) { ++progressCalls; }, cancel), QString());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll() == cli);
    f.close();
    QVERIFY(progressCalls > 0);

    // an edit at sample 2000 (t = 10 s): the same as applying it by hand between two advances
    Params edited = recipe.initial;
    edited.set(P::heave_amp, 0.9);
    recipe.edits.push_back({2000, edited});
    std::ostringstream ref2;
    {
        CsvSink s2(ref2);
        Simulation sim(recipe.initial);
        sim.advanceTo(10.0, s2);
        sim.setParams(edited);
        sim.advanceTo(20.0, s2);
    }
    QCOMPARE(writeRecipeCsv(recipe, 4001, path, {}, cancel), QString());
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll().toStdString() == ref2.str());
    f.close();
    // cancelled: nothing written over the old file
    cancel = true;
    QCOMPARE(writeRecipeCsv(recipe, 4001, path, {}, cancel), QStringLiteral("cancelled"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll().toStdString() == ref2.str());
    // an unwritable target gives a message, not a crash
    cancel = false;
    QVERIFY(!writeRecipeCsv(recipe, 10, dir.filePath(QStringLiteral("no/such/dir/run.csv")), {}, cancel).isEmpty());
}

void UiLogicTest::messagesAreShortAndEscaped() {
    const QString huge = QStringLiteral("scenario: unknown key \"") + QString(10'000'000, QLatin1Char('k')) +
                         QStringLiteral("\" (allowed: D_sea, ...)");
    const QString m = shortMessage(huge);
    QVERIFY(m.size() <= kMaxMessageChars + 1);
    QVERIFY(m.startsWith(QStringLiteral("scenario: unknown key")));
    QVERIFY(m.contains(QStringLiteral("\u2026")));
    const QString ctl = shortMessage(std::string_view("bad\x01value\x1b[31m"));
    QVERIFY(ctl.contains(QStringLiteral("\\x01")));
    QVERIFY(!ctl.contains(QChar(0x1b)));
    QCOMPARE(shortMessage(QStringLiteral("k6 = 5 is outside [1e4, 1e9] N/m")),
             QStringLiteral("k6 = 5 is outside [1e4, 1e9] N/m"));
}

void UiLogicTest::decimationKeepsEveryExtremum() {
    Recorded r(60 * 200);
    const RunStore& h = *r.store;
    const DecimationField fields[] = {{Sig::heave, 1.0, 0.0}, {Sig::bit_load, 1e-3, 0.0}};
    std::vector<QList<QPointF>> out;
    std::vector<FieldRange> ranges;
    const double bucket = 60.0 / 1000;  // 1000 px columns
    decimateMinMax(h, 0, h.rows(), bucket, 0, 60, fields, out, ranges);
    QCOMPARE(out.size(), std::size_t{2});
    QVERIFY(out[0].size() <= 2 * 1000 + 2);
    QVERIFY(out[0].size() >= 1000);
    // every point is a real sample, and the global extremes are kept
    double mn = 1e9, mx = -1e9;
    for (const QPointF& p : out[1]) {
        const long k = h.nearest(p.x());
        QCOMPARE(h.time(k), p.x());
        QCOMPARE(static_cast<double>(h.value(k, Sig::bit_load)) * 1e-3, p.y());
        mn = std::min(mn, p.y());
        mx = std::max(mx, p.y());
    }
    double tmn = 1e9, tmx = -1e9;
    for (long i = 0; i < h.rows(); ++i) {
        tmn = std::min(tmn, static_cast<double>(h.value(i, Sig::bit_load)) * 1e-3);
        tmx = std::max(tmx, static_cast<double>(h.value(i, Sig::bit_load)) * 1e-3);
    }
    QCOMPARE(mn, tmn);
    QCOMPARE(mx, tmx);
    QVERIFY(ranges[1].valid);
    QCOMPARE(ranges[1].min, tmn);
    QCOMPARE(ranges[1].max, tmx);
    for (qsizetype i = 1; i < out[0].size(); ++i) QVERIFY(out[0][i].x() > out[0][i - 1].x());
}

void UiLogicTest::decimationIsRawWhenZoomedIn() {
    Recorded r(2000);
    const RunStore& h = *r.store;
    const DecimationField fields[] = {{Sig::rope_load, 1.0, 0.0}};
    std::vector<QList<QPointF>> out;
    std::vector<FieldRange> ranges;
    const long i0 = h.lowerBound(2.0), i1 = h.lowerBound(3.0);
    decimateMinMax(h, i0, i1, 1.0 / 1000, 2.0, 3.0, fields, out, ranges);  // 1 ms columns
    QCOMPARE(static_cast<long>(out[0].size()), i1 - i0);
    for (qsizetype i = 0; i < out[0].size(); ++i)
        QCOMPARE(out[0][i].y(), static_cast<double>(h.value(i0 + static_cast<long>(i), Sig::rope_load)));
    // "about static": the offset is removed before scaling
    const DecimationField about[] = {{Sig::rope_load, 1e-3, 1.25e6}};
    decimateMinMax(h, i0, i1, 1.0 / 1000, 2.0, 3.0, about, out, ranges);
    QCOMPARE(out[0][0].y(), (static_cast<double>(h.value(i0, Sig::rope_load)) - 1.25e6) * 1e-3);
}

void UiLogicTest::decimationIsStableWhileScrolling() {
    Recorded r(30 * 200);
    const RunStore& h = *r.store;
    const DecimationField fields[] = {{Sig::bit_load, 1.0, 0.0}};
    std::vector<QList<QPointF>> a, b;
    std::vector<FieldRange> ranges;
    const double bucket = 0.05;
    decimateMinMax(h, h.lowerBound(5.0), h.lowerBound(25.0), bucket, 5, 25, fields, a, ranges);
    decimateMinMax(h, h.lowerBound(5.5), h.lowerBound(25.5), bucket, 5.5, 25.5, fields, b, ranges);
    // buckets are aligned to absolute time: the overlap is drawn identically
    QList<QPointF> aTail, bHead;
    for (const QPointF& p : a[0]) if (p.x() >= 6.0 && p.x() < 24.0) aTail << p;
    for (const QPointF& p : b[0]) if (p.x() >= 6.0 && p.x() < 24.0) bHead << p;
    QCOMPARE(aTail, bHead);
}

void UiLogicTest::strokeReversalsOncePerExtremumDespiteChatter() {
    StrokeReversalDetector d(2e-3);
    int count = 0;
    std::vector<double> times;
    for (long k = 0; k < 100 * 200; ++k) {
        const double t = static_cast<double>(k) * kDt;
        double s = 0.6 * std::sin(2 * std::numbers::pi * t / 10);
        s += 2e-4 * std::sin(2 * std::numbers::pi * 40 * t);  // chatter around the extremes
        if (auto m = d.feed(t, s)) {
            ++count;
            times.push_back(m->t);
        }
    }
    // 100 s of a 10 s period: extremes at 2.5, 7.5, ..., 97.5
    QCOMPARE(count, 20);
    for (std::size_t i = 0; i < times.size(); ++i)
        QVERIFY(std::abs(times[i] - (2.5 + 5.0 * static_cast<double>(i))) < 0.05);
}

void UiLogicTest::liftOffsFollowTheSpecDefinition() {
    LiftOffDetector d;
    const double loads[] = {5, 3, 0, 0, 2, 0, 1, 1, 0};
    int n = 0;
    for (int k = 0; k < 9; ++k)
        if (d.feed(k * kDt, loads[k])) ++n;
    QCOMPARE(n, 3);
}

void UiLogicTest::kpiWindowEqualsComputeMetricsOnTheSameSamples() {
    KpiWindow w;
    w.configure(5, 10, kDt);  // 10000 samples
    QCOMPARE(w.capacity(), std::size_t{10000});
    std::vector<MetricSample> all;
    for (long k = 0; k < 23'456; ++k) {
        const MetricSample m = toMetricSample(modelSample(k).s);
        all.push_back(m);
        w.push(k, m);
    }
    const KpiResult r = w.compute(7, 1.0, false);
    QCOMPARE(r.runId, std::uint64_t{7});
    QCOMPARE(r.k1, 23'456L);
    QCOMPARE(r.k1 - r.k0, 10'000L);
    QVERIFY(!r.partial);
    const std::vector<MetricSample> window(all.begin() + r.k0, all.begin() + r.k1);
    QVERIFY(r.metrics == computeMetrics(window, kDt, 1.0, false));

    // a prime count while filling: a few samples fewer, FFT-friendly, stated exactly
    KpiWindow f;
    f.configure(5, 10, kDt);
    for (long k = 0; k < 9973; ++k) f.push(k, all[static_cast<std::size_t>(k)]);
    const KpiResult p = f.compute(1, 1.0, false);
    QVERIFY(p.partial);
    QCOMPARE(p.k1, 9973L);
    QVERIFY(p.k1 - p.k0 <= 9973 && p.k1 - p.k0 > 9500);
    QCOMPARE(static_cast<std::size_t>(p.k1 - p.k0), fftFriendlyCount(9973));
    const std::vector<MetricSample> pw(all.begin() + p.k0, all.begin() + p.k1);
    QVERIFY(p.metrics == computeMetrics(pw, kDt, 1.0, false));
    QCOMPARE(fftFriendlyCount(10000), std::size_t{10000});
}

void UiLogicTest::mailboxKeepsLatestValuePerKey() {
    EditMailbox box;
    for (int i = 0; i <= 100; ++i) box.post(P::heave_amp, 0.01 * i);
    box.post(P::D_sea, 500);
    box.post(1, P::D_sea, 300);  // lane B: its own key
    const auto edits = box.take();
    QCOMPARE(edits.size(), std::size_t{3});
    for (const ParamEdit& e : edits) {
        if (e.id == P::heave_amp) QCOMPARE(e.value, 1.0);
        else QCOMPARE(e.value, e.lane == 0 ? 500.0 : 300.0);
    }
    QVERIFY(box.empty());
}

QTEST_GUILESS_MAIN(UiLogicTest)
#include "ui_logic_test.moc"
