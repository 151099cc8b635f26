// How many ticks an axis can label: the tick step for an axis of a given length and label
// width, so that neighbouring labels always keep a gap of at least kLabelGap label widths (a
// 1227-s run on a narrow chart gets 200-s rather than 100-s ticks). The ticks themselves are
// niceRange()'s multiples of 1, 2, 2.5 or 5 x 10^k (axis_scaler.h).
// Also the padded range that keeps a chart's first and last data points inside its frame.
// Thread: pure functions, any thread (no Qt).
#pragma once

#include <functional>

#include "ui/views/axis_scaler.h"

namespace heavelab::ui::charts {

inline constexpr double kLabelGap = 1.0;  // free space between two labels, in label widths

// Nice ticks for the axis range [lo, hi] drawn axisPx long: niceRange(lo, hi, n, 0) for the
// largest n <= maxTicks whose labels (labelWidth(value, decimals) pixels wide, at the range's
// ends) keep the gap; n = 1 when none does.
NiceRange ticksForAxis(double lo, double hi, double axisPx,
                       const std::function<double(double value, int decimals)>& labelWidth, int maxTicks = 10);
// [lo, hi] widened by pad x span on each side (log: in log10 space), so markers drawn at the
// first and last points are not cut by the frame; a zero span gets +-pad x |lo| (or +-0.5).
void padRange(double& lo, double& hi, bool log, double pad = 0.04);

}  // namespace heavelab::ui::charts
