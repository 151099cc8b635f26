// SweepPlot: the Sweep tab's result picture — a KPI against parameter 1 (a line with the cases
// as dots, on ChartWidget; a log x axis when parameter 1 is log-spaced) or, for two parameters,
// a heat map over both with a colour bar. The KPI is shown with its name, unit and display
// factor from the KPI table (kpi_catalog.h); the x range is padded so the first and last cases'
// dots are drawn whole. Also the case nearest a hovered x (nearest as the axis shows it) and the
// picture as PNG (2x) or SVG.
// Thread: UI thread only.
#pragma once

#include <QString>
#include <QStringList>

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
    void nameSeries(const QString& kpi);  // the line's legend: the KPI's name

    QString seriesKpi_;  // the KPI the line series is named after
    QStackedWidget* stack_;
    ChartWidget* line_;
    HeatMap* heat_;
};

// The values of a swept axis as the plot, its hover and the report show them: numbers at 4
// significant digits without trailing zeros ("5792", "77250", "1.2e+06" from a million on; up to
// 6 digits where 4 would make two values look equal), choice and flag values as typed.
QStringList axisValueTexts(const study::SweepAxis& axis);
// Case `index` for people: "k6 = 5792 N/m, k_bs = 1e+04 N/m".
QString caseValuesText(const study::Sweep& sweep, std::size_t index);

}  // namespace heavelab::ui
