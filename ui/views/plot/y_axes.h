// The y axes of a PlotChart: which shown trace goes on which axis, each axis's smallest span,
// and its range per refresh by the chart's y mode — auto (AxisScaler: grows at once, shrinks
// with hysteresis), about static (the same on the offset-free values), fixed (the user's range
// on the left axis).
// Thread: UI thread only.
#pragma once

#include <cstddef>

#include "ui/views/plot/plot_chart.h"

namespace heavelab::ui {

// c.axes, c.shown and c.axisOf from c.cfg.traces: a quantity takes the first free axis or
// shares the one it has; a third quantity has no axis (the Traces menu prevents it).
void planAxes(PlotChart& c);
// Fresh scalers with the axes' smallest spans, and the axes' titles before any data.
void resetAxes(PlotChart& c, int index);
// The axes' ranges for the points just decimated (c.ranges, `lanes` per trace) at wall time now.
void updateYAxes(PlotChart& c, std::size_t lanes, double now);

}  // namespace heavelab::ui
