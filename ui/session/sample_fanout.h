// SampleFanout: where each sample of a lane goes on the worker thread — the lane's record file,
// its first row (the static equilibrium the charts show motion about), the stroke-reversal and
// lift-off detectors (markers), both KPI windows, the plausibility checks, and for lane A the
// driller's console — and the batches that tell the UI how far each record has got.
// Thread: the worker's.
#pragma once

#include <vector>

#include "model/run/simulation.h"
#include "ui/session/lane_set.h"

namespace heavelab::ui {

class ConsoleSession;

class SampleFanout {
public:
    explicit SampleFanout(ConsoleSession& console) : console_(console) {}

    void onSample(Lane& lane, const Sample& s);
    // Flushes every lane's record and returns a batch for each lane with new rows or markers.
    static std::vector<SimBatch> takeBatches(LaneSet& lanes);

    // Plausibility flags raised since the last call, all lanes.
    unsigned takeWarnings();
    // New samples reached the KPI windows since the last clearKpiDirty().
    bool kpiDirty() const { return kpiDirty_; }
    void clearKpiDirty() { kpiDirty_ = false; }

private:
    ConsoleSession& console_;
    unsigned warnings_ = 0;
    bool kpiDirty_ = false;
};

}  // namespace heavelab::ui
