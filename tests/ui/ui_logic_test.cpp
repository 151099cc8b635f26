// Unit tests of the UI layer's logic (no window): min/max decimation, nice axis ranges with
// hysteresis, the bounded history ring, marker detectors, the KPI window, the edit mailbox and
// the CSV spool.
#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>
#include <numbers>
#include <sstream>

#include "model/csv_writer.h"
#include "model/metrics.h"
#include "ui/axis_scaler.h"
#include "ui/csv_spool.h"
#include "ui/decimator.h"
#include "ui/edit_mailbox.h"
#include "ui/event_detectors.h"
#include "ui/history_buffer.h"
#include "ui/kpi_window.h"

using namespace heavelab;
using namespace heavelab::ui;

namespace {

constexpr double kDt = 0.005;

PlotSample synthetic(long k) {
    const double t = static_cast<double>(k) * kDt;
    PlotSample s;
    s.t = t;
    s.heave = 0.6 * std::sin(2 * std::numbers::pi * t / 10);
    s.stroke = s.heave;
    s.bitLoad = 60e3 + 3e3 * std::sin(2 * std::numbers::pi * 1.9 * t);
    s.ropeLoad = 1.25e6 + 5e3 * std::cos(2 * std::numbers::pi * 0.7 * t);
    return s;
}

std::vector<PlotSample> batch(long k0, long n) {
    std::vector<PlotSample> v;
    for (long k = k0; k < k0 + n; ++k) v.push_back(synthetic(k));
    return v;
}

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
    void historyIsBoundedAndOrdered();
    void decimationKeepsEveryExtremum();
    void decimationIsRawWhenZoomedIn();
    void decimationIsStableWhileScrolling();
    void strokeReversalsOncePerExtremumDespiteChatter();
    void liftOffsFollowTheSpecDefinition();
    void kpiWindowEqualsComputeMetricsOnTheSameSamples();
    void mailboxKeepsLatestValuePerKey();
    void spoolEqualsCsvSinkAndTruncates();
    void spoolStopsAtItsLimit();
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

void UiLogicTest::historyIsBoundedAndOrdered() {
    HistoryBuffer h(600.0, 125'000);
    // one hour at 200 Hz in batches of 40 samples
    const long total = 3600 * 200;
    for (long k = 0; k < total; k += 40) h.append(batch(k, 40));
    QVERIFY(h.size() <= h.capacity());
    QVERIFY(h.lastTime() - h.firstTime() <= 600.0 + 1e-9);
    QCOMPARE(h.lastTime(), static_cast<double>(total - 1) * kDt);
    for (std::size_t i = 1; i < h.size(); i += 997) QVERIFY(h.at(i).t > h.at(i - 1).t);
    const double probe = h.lastTime() - 100.0;
    const std::size_t lb = h.lowerBound(probe);
    QVERIFY(h.at(lb).t >= probe && h.at(lb - 1).t < probe);
    QCOMPARE(h.at(h.nearest(probe + 0.0021)).t, h.at(lb).t);
    // a huge batch keeps only what fits
    HistoryBuffer small(600.0, 1000);
    small.append(batch(0, 5000));
    QCOMPARE(small.size(), std::size_t{1000});
    QCOMPARE(small.lastTime(), 4999 * kDt);
}

void UiLogicTest::decimationKeepsEveryExtremum() {
    HistoryBuffer h;
    h.append(batch(0, 60 * 200));
    const DecimationField fields[] = {{&PlotSample::heave, 1.0}, {&PlotSample::bitLoad, 1e-3}};
    std::vector<QList<QPointF>> out;
    std::vector<FieldRange> ranges;
    const double bucket = 60.0 / 1000;  // 1000 px columns
    decimateMinMax(h, 0, h.size(), bucket, 0, 60, fields, out, ranges);
    QCOMPARE(out.size(), std::size_t{2});
    QVERIFY(out[0].size() <= 2 * 1000 + 2);
    QVERIFY(out[0].size() >= 1000);
    // every point is a real sample, and the global extremes are kept
    double mn = 1e9, mx = -1e9;
    for (const QPointF& p : out[1]) {
        const PlotSample& s = h.at(h.nearest(p.x()));
        QCOMPARE(s.t, p.x());
        QCOMPARE(s.bitLoad * 1e-3, p.y());
        mn = std::min(mn, p.y());
        mx = std::max(mx, p.y());
    }
    double tmn = 1e9, tmx = -1e9;
    for (std::size_t i = 0; i < h.size(); ++i) {
        tmn = std::min(tmn, h.at(i).bitLoad * 1e-3);
        tmx = std::max(tmx, h.at(i).bitLoad * 1e-3);
    }
    QCOMPARE(mn, tmn);
    QCOMPARE(mx, tmx);
    QVERIFY(ranges[1].valid);
    QCOMPARE(ranges[1].min, tmn);
    QCOMPARE(ranges[1].max, tmx);
    for (qsizetype i = 1; i < out[0].size(); ++i) QVERIFY(out[0][i].x() > out[0][i - 1].x());
}

void UiLogicTest::decimationIsRawWhenZoomedIn() {
    HistoryBuffer h;
    h.append(batch(0, 2000));
    const DecimationField fields[] = {{&PlotSample::ropeLoad, 1.0}};
    std::vector<QList<QPointF>> out;
    std::vector<FieldRange> ranges;
    const std::size_t i0 = h.lowerBound(2.0), i1 = h.lowerBound(3.0);
    decimateMinMax(h, i0, i1, 1.0 / 1000, 2.0, 3.0, fields, out, ranges);  // 1 ms columns
    QCOMPARE(static_cast<std::size_t>(out[0].size()), i1 - i0);
    for (qsizetype i = 0; i < out[0].size(); ++i)
        QCOMPARE(out[0][i].y(), h.at(i0 + static_cast<std::size_t>(i)).ropeLoad);
}

void UiLogicTest::decimationIsStableWhileScrolling() {
    HistoryBuffer h;
    h.append(batch(0, 30 * 200));
    const DecimationField fields[] = {{&PlotSample::bitLoad, 1.0}};
    std::vector<QList<QPointF>> a, b;
    std::vector<FieldRange> r;
    const double bucket = 0.05;
    decimateMinMax(h, h.lowerBound(5.0), h.lowerBound(25.0), bucket, 5, 25, fields, a, r);
    decimateMinMax(h, h.lowerBound(5.5), h.lowerBound(25.5), bucket, 5.5, 25.5, fields, b, r);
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
    const auto edits = box.take();
    QCOMPARE(edits.size(), std::size_t{2});
    for (const auto& [id, v] : edits) {
        if (id == P::heave_amp) QCOMPARE(v, 1.0);
        else QCOMPARE(v, 500.0);
    }
    QVERIFY(box.empty());
}

void UiLogicTest::spoolEqualsCsvSinkAndTruncates() {
    QTemporaryDir dir;
    CsvSpool spool;
    QVERIFY2(spool.isOpen(), qPrintable(spool.errorString()));
    std::ostringstream ref;
    CsvSink sink(ref);
    for (long k = 0; k < 5000; ++k) {
        spool.write(modelSample(k));
        sink.onSample(modelSample(k));
    }
    const QString path = dir.filePath(QStringLiteral("run.csv"));
    QCOMPARE(spool.copyTo(path), QString());
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll().toStdString() == ref.str());
    f.close();

    spool.truncate();
    spool.write(modelSample(0));
    QCOMPARE(spool.copyTo(path), QString());
    std::ostringstream one;
    CsvSink s1(one);
    s1.onSample(modelSample(0));
    QVERIFY(f.open(QIODevice::ReadOnly));
    QVERIFY(f.readAll().toStdString() == one.str());
    // an unwritable target gives a message, not a crash
    QVERIFY(!spool.copyTo(dir.filePath(QStringLiteral("no/such/dir/run.csv"))).isEmpty());
}

void UiLogicTest::spoolStopsAtItsLimit() {
    CsvSpool spool(100'000);
    for (long k = 0; k < 5000; ++k) spool.write(modelSample(k));
    QVERIFY(spool.full());
    QVERIFY(spool.bytes() < 100'000 + (1 << 18));
    spool.truncate();
    QVERIFY(!spool.full());
}

QTEST_GUILESS_MAIN(UiLogicTest)
#include "ui_logic_test.moc"
