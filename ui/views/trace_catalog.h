// The trace catalog: how each signal of the model's signal table (model/signal_table.h) is
// shown — label, display unit and scale, quantity (which charts can share an axis), colour,
// read-out decimals and the chart it is on by default — and the default chart layout.
// Adding a plotted signal: one row in model/signal_table.cpp (+ its computation) and one row
// here. Thread: pure data, any thread.
#pragma once

#include <QColor>
#include <QString>

#include <vector>

#include "model/physics/signal_table.h"
#include "ui/views/unit_system.h"

namespace heavelab::ui {

struct TraceInfo {
    Sig sig;
    QString label;     // legend text
    QString shortName; // read-out text: "x7"
    Quantity quantity;
    QColor color;
    int defaultChart;  // -1: on no chart by default
};

// One entry per signal, in Sig order.
const std::vector<TraceInfo>& traceCatalog();
const TraceInfo& traceInfo(Sig s);

// Display unit of a quantity in the current unit system (unit_system.h); "about static" shows
// lengths on the fine scale (mm, in), relative to the balanced equilibrium (t = 0).
struct DisplayScale {
    QString unit;
    double factor = 1;  // display = SI * factor
    int decimals = 3;   // read-out decimals
};
DisplayScale displayScale(Quantity q, bool aboutStatic);
// The chart layout keeps spans and fixed ranges in the SI system's display units (kN, m, mm):
// such a value in the current display unit, and back.
double layoutToShown(Quantity q, bool aboutStatic, double layoutValue);
double shownToLayout(Quantity q, bool aboutStatic, double shown);

// How a chart's y axes find their range.
enum class YMode {
    kAuto,        // follows the visible data (grows at once, shrinks with hysteresis)
    kFixed,       // the user's range (display units of the left axis)
    kAboutStatic  // offset removed: deviation from the t = 0 equilibrium (lengths in mm)
};

struct ChartConfig {
    QString title;
    std::vector<Sig> traces;
    YMode mode = YMode::kAuto;
    double fixedLo = 0, fixedHi = 1;  // kFixed, left axis, layout units (SI system: kN, m, MPa)
    double minSpan = 0;               // kAuto/kAboutStatic: smallest span, left axis, layout units (0 = default)
};

std::vector<ChartConfig> defaultCharts();
QString yModeName(YMode m);

}  // namespace heavelab::ui
