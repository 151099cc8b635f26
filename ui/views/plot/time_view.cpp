#include "ui/views/plot/time_view.h"

#include <algorithm>
#include <utility>

namespace heavelab::ui {

TimeRange TimeView::range(const RunExtent& run) const {
    if (!follow_) return view_;
    const double end = std::max(run.last, window_);
    return {end - window_, end};
}

void TimeView::setWindow(double seconds) { window_ = std::clamp(seconds, kMinWindow, kMaxWindow); }

bool TimeView::setFollow(bool follow, const RunExtent& run) {
    if (follow == follow_) return false;
    if (!follow) view_ = range(run);
    follow_ = follow;
    return true;
}

TimeRange TimeView::clamped(double a, double b, const RunExtent& run) {
    const double span = std::clamp(b - a, kMinSpan, kMaxSpan);
    b = a + span;
    if (run.empty) return {a, b};
    // the whole run can be reached, and nothing before its first sample or after its last
    const double lo = run.first, hi = std::max(run.last, lo + span);
    if (a < lo) {
        a = lo;
        b = lo + span;
    }
    if (b > hi) {
        b = hi;
        a = std::max(lo, hi - span);
    }
    return {a, b};
}

bool TimeView::still(TimeRange r) {
    const bool wasFollowing = follow_;
    follow_ = false;
    view_ = r;
    return wasFollowing;
}

bool TimeView::setView(double a, double b, const RunExtent& run) {
    if (b < a) std::swap(a, b);
    return still(clamped(a, b, run));
}

bool TimeView::zoom(double factor, double anchor, const RunExtent& run) {
    const TimeRange r = range(run);
    const double span = std::clamp(r.span() * factor, kMinSpan, kMaxSpan);
    const double f = span / r.span();
    const double at = std::clamp(anchor, r.start, r.end);
    return setView(at - (at - r.start) * f, at + (r.end - at) * f, run);
}

bool TimeView::pan(double seconds, const RunExtent& run) {
    const TimeRange r = range(run);
    return setView(r.start + seconds, r.end + seconds, run);
}

bool TimeView::showStart(const RunExtent& run) {
    const double span = range(run).span();
    return setView(run.first, run.first + span, run);
}

void TimeView::beginDrag(double x, const RunExtent& run) {
    dragX_ = x;
    dragFrom_ = range(run);
}

bool TimeView::dragTo(double x, double plotWidth, const RunExtent& run) {
    const double dt = -(x - dragX_) / plotWidth * dragFrom_.span();
    return still(clamped(dragFrom_.start + dt, dragFrom_.end + dt, run));
}

}  // namespace heavelab::ui
