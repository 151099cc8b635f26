// The chart layout in QSettings (saved with the window): an array "charts", one entry per
// chart with its traces (signal keys), y mode and fixed range. Reading starts from the default
// charts: unknown signal keys are dropped, an unknown y mode keeps the default, and a fixed
// mode without a valid range (hi > lo) falls back to auto.
// Thread: UI thread (QSettings).
#pragma once

#include <vector>

#include "ui/views/trace_catalog.h"

class QSettings;

namespace heavelab::ui {

void writeChartLayout(QSettings& s, const std::vector<ChartConfig>& charts);
// The stored configs of at most maxCharts charts (fewer when fewer were saved).
std::vector<ChartConfig> readChartLayout(QSettings& s, int maxCharts);

}  // namespace heavelab::ui
