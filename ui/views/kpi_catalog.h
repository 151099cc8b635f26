// The one table of how a KPI is shown to people: for every metric of model/analysis/metrics.h
// (values in kN, m, mm, fractions) its label, display unit and factor (shown = metric x
// factor), decimals for the KPI dock and a tip. The KPI dock shows the first kDockKpis rows;
// the report, the sweep plot and its hover read the same rows, so a KPI has one name
// everywhere. Also the number format of 3-4 significant digits used by the report and the
// study views. Thread: pure data and functions, any thread.
#pragma once

#include <QString>

#include <span>
#include <string_view>

namespace heavelab::ui {

struct KpiDef {
    const char* metric;  // metric name (model/analysis/metrics.h)
    const char* label;   // "Bit load peak-to-peak"
    const char* unit;    // display unit, "" for a count
    double factor;       // metric value -> shown value
    int decimals;        // the KPI dock's fixed decimals
    const char* tip;
};

// Every metric, the KPI dock's rows first.
std::span<const KpiDef> kpiTable();
std::span<const KpiDef> dockKpis();
// The row of a metric name; nullptr for a name not in the table.
const KpiDef* findKpi(std::string_view metric);
// In the window's unit system (unit_system.h): "Bit load peak-to-peak [kN]" ([klbf] in oilfield),
// "Bit lift-offs"; the metric name itself when not in the table.
QString kpiTitle(std::string_view metric);
// The display unit ("kN", "klbf", "%", "" for a count) in the window's unit system.
QString kpiUnit(std::string_view metric);
// A metric value in its display unit (x factor, then the unit system); the value itself when
// not in the table.
double kpiShown(std::string_view metric, double value);

// v with `digits` significant digits, trailing zeros kept ("60.00", "0.01230", "1234"), at most
// 6 decimals (smaller values in exponent form, "1.230e-07"); "0" for zero, "\u2013" for NaN.
QString significantText(double v, int digits = 4);

}  // namespace heavelab::ui
