// Each lane's samples to its record, detectors, KPI windows and (lane A) the console
// (sample_fanout.h).
#include "ui/session/sample_fanout.h"

#include "model/analysis/plausibility.h"
#include "model/physics/signal_table.h"
#include "ui/session/console_session.h"
#include "ui/session/run_record.h"

namespace heavelab::ui {

void SampleFanout::onSample(Lane& l, const Sample& s) {
    l.record->append(s);
    const long k = l.samples++;
    if (k == 0)
        for (std::size_t i = 0; i < kSignalCount; ++i)
            l.pending.staticRow[i] = static_cast<float>(signalTable()[i].read(s));
    if (auto m = l.reversals.feed(s.t, s.s.stroke)) l.mark(*m);
    if (auto m = l.liftOffs.feed(s.t, s.s.bitLoad)) l.mark(*m);
    const MetricSample ms = toMetricSample(s.s);
    l.kpi.push(k, ms);
    l.scenarioKpi.push(k, ms);
    warnings_ |= checkPlausibility(l.sim->constants(), s.s);
    kpiDirty_ = true;
    if (l.index == 0) console_.onSample(s, k);
}

std::vector<SimBatch> SampleFanout::takeBatches(LaneSet& lanes) {
    std::vector<SimBatch> batches;
    for (const auto& lp : lanes) {
        Lane& l = *lp;
        l.record->flush();
        if (l.record->writtenRows() == l.pending.rows && l.pending.markers.empty()) continue;
        l.pending.firstRow = l.record->firstRow();
        l.pending.rows = l.record->writtenRows();
        batches.push_back(l.pending);
        l.pending.markers.clear();
    }
    return batches;
}

unsigned SampleFanout::takeWarnings() {
    const unsigned w = warnings_;
    warnings_ = 0;
    return w;
}

}  // namespace heavelab::ui
