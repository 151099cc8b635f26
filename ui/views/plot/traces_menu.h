// TracesMenu: the menu of a chart's "Traces" button — which signals the chart shows (every
// signal of the trace catalog; once two quantities are on the chart, signals of a third are
// disabled), its y mode (auto, about the static position, a fixed range asked for in a
// dialog) and "Reset this chart". It stays open while signals are ticked on and off (several
// in one go); the y-mode entries close it as usual. It fills itself each time it opens, from
// the chart as it is then, and hands every choice to apply() as a whole new ChartConfig.
// Thread: UI thread only.
#pragma once

#include <QMenu>

#include <functional>

#include "ui/views/plot/plot_chart.h"

namespace heavelab::ui {

class TracesMenu final : public QMenu {
public:
    struct Hooks {
        std::function<const PlotChart&()> chart;        // the chart as it is now
        std::function<void(const ChartConfig&)> apply;  // the user chose this config
    };
    // defaults: what "Reset this chart" restores; dialogParent: the fixed-range dialog's.
    TracesMenu(ChartConfig defaults, Hooks hooks, QWidget* dialogParent, QWidget* parent);

protected:
    void mouseReleaseEvent(QMouseEvent* e) override;

private:
    void fill();
    void addSignals(const PlotChart& c);
    void addYModes(const PlotChart& c);
    void editFixedRange();

    ChartConfig defaults_;
    Hooks hooks_;
    QWidget* dialogParent_;
};

}  // namespace heavelab::ui
