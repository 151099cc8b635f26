// Report charts from the run record: a TimeChartSpec (charts/chart_render.h) of some signals of
// one or more lanes over a time window, in the trace catalog's display units and colours —
// what the one-click report and the training debrief ("the bit load around each event") draw.
// The first quantity of the signals goes on the left axis, a second one on the right (more are
// left out, as on the live charts); lanes are told apart by the dash pattern (A solid, B dashed,
// C dotted) and by " · B" in the legend. Min/max decimation to `columns` buckets keeps every
// peak. "About static" removes the t = 0 equilibrium (lengths in mm, forces in kN).
// Thread: UI thread (reads the run stores).
#pragma once

#include <QString>

#include <vector>

#include "model/physics/signal_table.h"
#include "ui/views/charts/chart_render.h"

namespace heavelab::ui {

class RunStore;

struct ReportChartOptions {
    bool aboutStatic = false;
    int columns = 1200;      // decimation buckets over [t0, t1]
    double minSpan = 0;      // smallest left-axis span, layout units (kN, m, mm)
    bool markEdits = false;  // edit markers of lane A as labelled vertical lines
};

TimeChartSpec timeChartOfStores(const std::vector<const RunStore*>& lanes, const std::vector<Sig>& sigs,
                                double t0, double t1, const ReportChartOptions& options = {});
inline TimeChartSpec timeChartOfStore(const RunStore& store, const std::vector<Sig>& sigs, double t0, double t1,
                                      const ReportChartOptions& options = {}) {
    return timeChartOfStores({&store}, sigs, t0, t1, options);
}

}  // namespace heavelab::ui
