// PlotChart: the state of one chart of the PlotPanel — its ChartConfig, the traces it actually
// shows and on which y axis (two quantities at most: left, then right), the y scalers, where
// each lane's scatter markers go, and the refresh's buffers. buildPlotChart turns a config into
// the ChartWidget's series: every shown trace once per lane, lanes told apart by the dash
// pattern (A solid, B dashed, C dotted), stroke reversals and bit lift-offs as scatters.
// Thread: UI thread only.
#pragma once

#include <QList>
#include <QPointF>
#include <QString>

#include <array>
#include <vector>

#include "ui/views/axis_scaler.h"
#include "ui/views/decimator.h"
#include "ui/views/trace_catalog.h"

class QToolButton;

namespace heavelab::ui {

class ChartWidget;

struct AxisPlan {
    bool used = false;
    Quantity quantity = Quantity::kLength;
};

struct PlotChart {
    ChartWidget* w = nullptr;
    QToolButton* button = nullptr;
    ChartConfig cfg;
    std::array<AxisPlan, 2> axes{};
    std::array<AxisScaler, 2> scaler{AxisScaler(1e-3), AxisScaler(1e-3)};
    std::vector<Sig> shown;                // traces actually on the chart (in cfg order)
    std::vector<int> axisOf;               // per shown trace
    std::vector<int> reversals, liftOffs;  // scatter index per lane (-1: none)
    std::vector<DecimationField> fields;
    std::vector<QList<QPointF>> points;  // [trace * lanes + lane]
    std::vector<FieldRange> ranges;      // idem
    std::vector<QList<QPointF>> lanePoints;
    std::vector<FieldRange> laneRanges;

    bool aboutStatic() const { return cfg.mode == YMode::kAboutStatic; }
    DisplayScale scaleOf(int axis) const;
    QString axisTitle(int axis) const;  // "Δ Displacement [mm]"
};

// Rebuilds chart `index` (its position in defaultCharts()) from its cfg for `lanes` lanes.
void buildPlotChart(PlotChart& c, int index, int lanes);

}  // namespace heavelab::ui
