// AxisScaler: y-axis ranges that follow the data without jitter.
//  * The range is always "nice": a multiple of a 1/2/2.5/5 x 10^k tick step, about 4-6 ticks.
//  * It grows at once when the data leaves it (so nothing is ever clipped),
//  * and shrinks only when the data has used less than kShrinkFraction of it for
//    kShrinkDelay seconds (hysteresis), so breathing signals do not make the axis pump.
// Thread: plain value object (UI thread).
#pragma once

namespace heavelab::ui {

struct NiceRange {
    double lo = 0, hi = 1, step = 0.25;
};

inline constexpr double kAxisPadding = 0.04;  // data margin inside the axis, fraction of span
inline constexpr int kAxisTicks = 7;          // at most this many tick intervals

// Nice range covering [lo, hi] padded by pad x span, with at most ~maxTicks intervals.
NiceRange niceRange(double lo, double hi, int maxTicks = kAxisTicks, double pad = kAxisPadding);
// Decimals needed to print multiples of step exactly (0.25 -> 2, 5 -> 0).
int decimalsForStep(double step);

class AxisScaler {
public:
    static constexpr double kShrinkFraction = 0.5;
    static constexpr double kShrinkDelay = 1.5;  // s of wall time

    explicit AxisScaler(double minSpan = 1e-3) : minSpan_(minSpan) {}
    void reset() { valid_ = false; }
    // Feeds the data range of the visible window at wall time now (s). Returns true if the
    // displayed range changed.
    bool update(double dataMin, double dataMax, double now);
    const NiceRange& range() const { return range_; }
    bool valid() const { return valid_; }

private:
    double minSpan_;
    bool valid_ = false;
    NiceRange range_;
    double smallSince_ = -1;  // wall time since which the data has been "small", or -1
};

}  // namespace heavelab::ui
