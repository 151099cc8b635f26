// TimeView: which span of simulated time the stacked charts show, and how the user moves it —
// the zoomer of the charts. Either following the run live (a rolling window ending at the last
// sample, never before t = window) or a still view anywhere in the run: zoom about a time, pan,
// drag by pixels, jump to the run's start. A still view is clamped to the run: its span to
// [kMinSpan, kMaxSpan], its start to the first sample, its end to the last sample (or
// first + span, when the run is shorter than the span).
// Thread: plain value object, no Qt; the caller passes the run's extent to every move.
#pragma once

namespace heavelab::ui {

// The times the run store holds (s); an empty run has no extent to clamp to.
struct RunExtent {
    bool empty = true;
    double first = 0;  // time of the oldest readable sample
    double last = 0;   // time of the newest sample (0 when empty)
};

struct TimeRange {
    double start = 0, end = 0;  // s
    double span() const { return end - start; }
};

class TimeView {
public:
    static constexpr double kMaxSpan = 3600.0;  // s: the widest view (one simulated hour)
    static constexpr double kMinSpan = 0.05;    // s: 10 samples
    static constexpr double kMinWindow = 10.0;  // s: the live window's limits
    static constexpr double kMaxWindow = 600.0;

    TimeRange range(const RunExtent& run) const;
    bool following() const { return follow_; }
    double window() const { return window_; }
    void setWindow(double seconds);  // clamped to [kMinWindow, kMaxWindow]

    // Each move below returns true when it changed the follow mode.
    // Leaving follow mode keeps the range last shown.
    bool setFollow(bool follow, const RunExtent& run);
    // A still view [a, b] (either order), clamped to the run.
    bool setView(double a, double b, const RunExtent& run);
    // Scales the span by factor, the anchor time (clamped into the view) staying in place.
    bool zoom(double factor, double anchor, const RunExtent& run);
    bool pan(double seconds, const RunExtent& run);
    // The first window of the run (or of what the record still holds), span unchanged.
    bool showStart(const RunExtent& run);
    // A mouse drag: press at widget x, then move to x over a plot area plotWidth px wide.
    void beginDrag(double x, const RunExtent& run);
    bool dragTo(double x, double plotWidth, const RunExtent& run);

    // [a, b] as a still view would show it.
    static TimeRange clamped(double a, double b, const RunExtent& run);

private:
    bool still(TimeRange r);

    bool follow_ = true;
    double window_ = 60;
    TimeRange view_{0, 60};  // when not following
    double dragX_ = 0;
    TimeRange dragFrom_;
};

}  // namespace heavelab::ui
