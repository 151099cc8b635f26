// The decimation hand-off of one refresh: for the visible rows of every lane's run store, one
// min/max pass per kBucketPx column (decimator.h), the y axes fitted to what is visible, then a
// sub-pixel Douglas-Peucker (kSimplifyTolerancePx) in the final pixel scale and one replace()
// per series.
// Thread: UI thread only.
#pragma once

#include <vector>

#include "ui/views/plot/plot_chart.h"
#include "ui/views/plot/time_view.h"

namespace heavelab::ui {

class RunStore;

// min/max bucket width and simplification tolerance, in pixels: a 2 px column keeps every
// visible extreme, 0.3 px is below what antialiased lines can show
inline constexpr double kBucketPx = 2.0;
inline constexpr double kSimplifyTolerancePx = 0.3;

// The rows one refresh reads: the view plus one sample either side (lines reach the edges).
struct RefreshWindow {
    TimeRange view;
    double plotWidth = 800;  // px of the plot area
    long k0 = 0, k1 = 0;     // rows [k0, k1) of lane A's store (every lane shares its time base)
};
RefreshWindow refreshWindow(const RunStore& laneA, TimeRange view, double plotWidth);

// Draws chart c for the lanes' stores (A first). live: the run scrolls (the y axes keep their
// hysteresis), otherwise they fit the data exactly. now: wall time, s. Returns the number of
// line points handed to the series.
int drawPlotChart(PlotChart& c, const std::vector<const RunStore*>& stores, const RefreshWindow& win, bool live,
                  double now);

}  // namespace heavelab::ui
