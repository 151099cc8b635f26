// SweepPlot: the Sweep tab's result picture — a KPI against parameter 1 (a line with the cases
// as dots, on ChartWidget; a log x axis when parameter 1 is log-spaced) or, for two parameters,
// a heat map over both with a colour bar. Also the case nearest a hovered x (nearest as the
// axis shows it) and the picture as PNG (2x) or SVG.
// Thread: UI thread only.
#pragma once

#include <QString>

#include <cstddef>
#include <optional>
#include <vector>

#include "model/study/sweep.h"

class QStackedWidget;
class QWidget;

namespace heavelab::ui {

class ChartWidget;
class HeatMap;

class SweepPlot {
public:
    explicit SweepPlot(QWidget* owner);  // the widgets are owner's children
    QStackedWidget* widget() const { return stack_; }
    ChartWidget* line() const { return line_; }
    HeatMap* heat() const { return heat_; }

    // A new sweep: axes, titles and the picture that fits it (empty until show()).
    void rebuild(const study::Sweep& sweep, bool logX, const QString& kpi);
    // The KPI of every case in case order (NaN: not run or failed).
    void show(const study::Sweep& sweep, const std::vector<double>& kpis, const QString& kpi);
    // The one-parameter case nearest x; nothing for two parameters.
    std::optional<std::size_t> caseNear(const study::Sweep& sweep, bool logX, double x) const;
    // Writes the picture shown to path (atomically); "" or a one-line error.
    QString exportPicture(const QString& path, bool svg);

private:
    QStackedWidget* stack_;
    ChartWidget* line_;
    HeatMap* heat_;
};

// The unit text of a metric name in the window's unit system: "bit_pp_kN" -> "kN" (SI) or "klbf"
// (oilfield), "liftoffs" -> "", and a metric's value in that unit.
QString metricUnit(const QString& metric);
double shownKpi(const QString& metric, double value);

}  // namespace heavelab::ui
