// The markers of the visible time span on the PlotPanel's charts: per lane, stroke reversals
// and bit lift-offs as scatter points on the charts that show stroke or bit load (at the
// chart's display scale and offset), and on every chart the vertical lines of the edits (one
// per lane's marker) and of the exercise's events (one line for the same event in every lane).
// Thread: UI thread only.
#pragma once

#include <vector>

#include "ui/views/plot/plot_chart.h"
#include "ui/views/plot/time_view.h"

namespace heavelab::ui {

class RunStore;

void placeMarkers(std::vector<PlotChart>& charts, const std::vector<const RunStore*>& stores, TimeRange view);

}  // namespace heavelab::ui
