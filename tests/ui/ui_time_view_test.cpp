// Unit tests of the charts' time view (ui/views/plot/time_view.h), no window: the visible range
// while following live, after leaving follow mode, and after pan, zoom, drag and "run start",
// each against the range worked out by hand from the rules in the header; and of the refresh
// pacing (ui/views/plot/refresh_pacer.h): which ticks draw.
#include <QTest>

#include <cmath>

#include "ui/views/plot/refresh_pacer.h"
#include "ui/views/plot/time_view.h"

using namespace heavelab::ui;

namespace {

RunExtent run(double first, double last) { return {false, first, last}; }

// the view is still at [a, b] of run r after a setView (no clamping involved in a..b)
TimeView stillAt(double a, double b, const RunExtent& r) {
    TimeView v;
    v.setView(a, b, r);
    return v;
}

}  // namespace

#define CHECK_RANGE(range, a, b)           \
    do {                                   \
        const TimeRange r_ = (range);      \
        QCOMPARE(r_.start, static_cast<double>(a)); \
        QCOMPARE(r_.end, static_cast<double>(b));   \
    } while (false)

class UiTimeViewTest : public QObject {
    Q_OBJECT
private slots:
    void followShowsTheLastWindowNeverBeforeZero();
    void windowIsClampedToItsLimits();
    void leavingFollowKeepsTheRangeShown();
    void panMovesAndStopsAtTheRunsEnds();
    void zoomKeepsTheAnchorAndClampsTheSpan();
    void dragPansByPixelsFromWhereItStarted();
    void stillViewsAreClampedToTheRun();
    void runStartIsTheOldestSampleTheRecordHolds();
    void pacerDrawsScrollingOncePastAPixelAndThrottlesFastRuns();
    void pacerDrawsEveryTickAfterAnEditOrAViewChange();
};

void UiTimeViewTest::followShowsTheLastWindowNeverBeforeZero() {
    const TimeView v;
    QVERIFY(v.following());
    CHECK_RANGE(v.range(RunExtent{}), 0, 60);  // no run yet: the first window
    CHECK_RANGE(v.range(run(0, 25)), 0, 60);   // shorter than the window: from t = 0
    CHECK_RANGE(v.range(run(0, 100)), 40, 100);
    CHECK_RANGE(v.range(run(500, 1000)), 940, 1000);
}

void UiTimeViewTest::windowIsClampedToItsLimits() {
    TimeView v;
    v.setWindow(5);
    QCOMPARE(v.window(), 10.0);
    CHECK_RANGE(v.range(run(0, 100)), 90, 100);
    v.setWindow(1000);
    QCOMPARE(v.window(), 600.0);
    CHECK_RANGE(v.range(run(0, 100)), 0, 600);
    CHECK_RANGE(v.range(run(0, 1000)), 400, 1000);
    v.setWindow(120);
    CHECK_RANGE(v.range(run(0, 1000)), 880, 1000);
}

void UiTimeViewTest::leavingFollowKeepsTheRangeShown() {
    TimeView v;
    QVERIFY(!v.setFollow(true, run(0, 100)));  // already following: no change
    QVERIFY(v.setFollow(false, run(0, 100)));
    QVERIFY(!v.following());
    QVERIFY(!v.setFollow(false, run(0, 200)));
    CHECK_RANGE(v.range(run(0, 200)), 40, 100);  // the run goes on, the view stays
    QVERIFY(v.setFollow(true, run(0, 200)));
    CHECK_RANGE(v.range(run(0, 200)), 140, 200);
}

void UiTimeViewTest::panMovesAndStopsAtTheRunsEnds() {
    const RunExtent r = run(0, 200);
    TimeView v = stillAt(40, 100, r);
    QVERIFY(!v.pan(30, r));  // already still: the follow mode does not change
    CHECK_RANGE(v.range(r), 70, 130);
    v.pan(-100, r);  // [-30, 30]: nothing before the first sample
    CHECK_RANGE(v.range(r), 0, 60);
    v.pan(500, r);  // [500, 560]: nothing after the last
    CHECK_RANGE(v.range(r), 140, 200);
    // panning while following leaves follow mode from the live window
    TimeView live;
    QVERIFY(live.pan(-20, r));
    QVERIFY(!live.following());
    CHECK_RANGE(live.range(r), 120, 180);
}

void UiTimeViewTest::zoomKeepsTheAnchorAndClampsTheSpan() {
    const RunExtent r = run(0, 200);
    TimeView v = stillAt(40, 100, r);
    v.zoom(0.5, 70, r);  // span 30 about t = 70: 15 s either side
    CHECK_RANGE(v.range(r), 55, 85);
    v = stillAt(40, 100, r);
    v.zoom(0.5, 100, r);  // anchored at the right edge
    CHECK_RANGE(v.range(r), 70, 100);
    v = stillAt(40, 100, r);
    v.zoom(2, -50, r);  // an anchor left of the view counts as its left edge
    CHECK_RANGE(v.range(r), 40, 160);
    // the narrowest span: 0.05 s, still about the anchor (f = 0.05 / 60)
    v = stillAt(40, 100, r);
    v.zoom(1e-6, 70, r);
    CHECK_RANGE(v.range(r), 70 - 30 * (0.05 / 60), 70 + 30 * (0.05 / 60));
    QVERIFY(std::abs(v.range(r).span() - TimeView::kMinSpan) < 1e-9);
    // the widest: one hour; [70 - 1800, 70 + 1800] moved to start at the run's first sample
    const RunExtent longRun = run(0, 10000);
    v = stillAt(40, 100, longRun);
    v.zoom(100, 70, longRun);
    CHECK_RANGE(v.range(longRun), 0, 3600);
    // the wheel while following: zoom about the cursor and stop following
    TimeView live;
    QVERIFY(live.zoom(0.5, 170, r));  // live window [140, 200]
    CHECK_RANGE(live.range(r), 155, 185);
}

void UiTimeViewTest::dragPansByPixelsFromWhereItStarted() {
    const RunExtent r = run(0, 200);
    TimeView v = stillAt(40, 100, r);
    v.beginDrag(300, r);
    v.dragTo(150, 600, r);  // 150 px left over 600 px of 60 s: 15 s later
    CHECK_RANGE(v.range(r), 55, 115);
    v.dragTo(450, 600, r);  // measured from the press, not from the last move
    CHECK_RANGE(v.range(r), 25, 85);
    TimeView live;  // [140, 200]
    live.beginDrag(0, r);
    QVERIFY(live.dragTo(60, 600, r));  // 60 px right: 6 s earlier, and no longer following
    CHECK_RANGE(live.range(r), 134, 194);
}

void UiTimeViewTest::stillViewsAreClampedToTheRun() {
    CHECK_RANGE(stillAt(100, 40, run(0, 200)).range(run(0, 200)), 40, 100);  // either order
    CHECK_RANGE(stillAt(10, 10, run(0, 200)).range(run(0, 200)), 10, 10.05);  // at least 0.05 s
    // a run shorter than the span: the span is kept, from the first sample
    CHECK_RANGE(stillAt(5, 65, run(0, 20)).range(run(0, 20)), 0, 60);
    // an empty run has nothing to clamp to
    CHECK_RANGE(stillAt(-10, 5, RunExtent{}).range(RunExtent{}), -10, 5);
    CHECK_RANGE(TimeView::clamped(-10, 5000, run(0, 8000)), 0, 3600);
}

void UiTimeViewTest::runStartIsTheOldestSampleTheRecordHolds() {
    // the record dropped its oldest segment: the run starts at 327.68 s now
    const RunExtent r = run(327.68, 2000);
    TimeView v;  // following: [1940, 2000]
    QVERIFY(v.showStart(r));
    CHECK_RANGE(v.range(r), 327.68, 327.68 + 60);
    TimeView empty;
    empty.showStart(RunExtent{});
    CHECK_RANGE(empty.range(RunExtent{}), 0, 60);
}

void UiTimeViewTest::pacerDrawsScrollingOncePastAPixelAndThrottlesFastRuns() {
    RefreshPacer p;
    QVERIFY(p.dirty());
    p.drawing(100);
    QVERIFY(!p.dirty());
    QVERIFY(p.takeData(5.0));  // the frame drew the run up to t = 5 s
    QVERIFY(!p.takeData(5.0));
    QCOMPARE(p.drawnUpTo(), 5.0);
    p.markData();
    QVERIFY(p.dirty());
    QVERIFY(p.onlyScrolling(120));
    QVERIFY(!p.scrollDue(120, 1.4));  // below 1.5 px: the picture would not move visibly
    QVERIFY(p.scrollDue(120, 1.5));
    QVERIFY(p.scrollDue(150, 60.0));   // 60 px a frame is not yet fast
    QVERIFY(!p.scrollDue(150, 61.0));  // fast, and only 50 ms since the frame at 100 ms
    QVERIFY(!p.scrollDue(179, 61.0));
    QVERIFY(p.scrollDue(180, 61.0));   // 80 ms since
}

void UiTimeViewTest::pacerDrawsEveryTickAfterAnEditOrAViewChange() {
    RefreshPacer p;
    p.drawing(0);
    p.drawPromptly(200);  // an edit: draw every tick for 150 ms
    QVERIFY(p.dirty());
    QVERIFY(p.prompt(349));
    QVERIFY(!p.prompt(350));
    QVERIFY(!p.onlyScrolling(349));
    p.drawing(300);
    p.markData();
    QVERIFY(!p.onlyScrolling(340));  // still in the prompt period: data draws at once
    QVERIFY(p.onlyScrolling(360));
    p.markDirty();  // a view change
    QVERIFY(!p.onlyScrolling(360));
}

QTEST_GUILESS_MAIN(UiTimeViewTest)
#include "ui_time_view_test.moc"
