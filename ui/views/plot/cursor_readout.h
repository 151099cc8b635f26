// The cursor read-out under the PlotPanel's charts: hovering a chart shows the sample nearest
// the cursor time — its time, then per chart every shown trace's value in each lane, in the
// chart's display units (offset removed in "about static") — or, with no cursor, how to use
// the charts.
// Thread: UI thread only.
#pragma once

#include <QString>

#include <optional>
#include <vector>

#include "ui/views/plot/plot_chart.h"

class QLabel;
class QWidget;

namespace heavelab::ui {

class RunStore;

// The monospace, selectable, word-wrapped label (object name "cursorReadout").
QLabel* makeReadoutLabel(QWidget* parent);
QString readoutHint();
// The values at the row nearest t (lane A first); nothing when lane A has no such row.
std::optional<QString> readoutText(const std::vector<PlotChart>& charts, const std::vector<const RunStore*>& stores, double t);

}  // namespace heavelab::ui
