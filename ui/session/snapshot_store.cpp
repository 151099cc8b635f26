// Snapshots of the live run and the way back to them (snapshot_store.h).
#include "ui/session/snapshot_store.h"

#include <algorithm>
#include <exception>

#include "ui/session/messages.h"
#include "ui/session/run_record.h"

namespace heavelab::ui {

std::optional<LaneFailure> captureLanes(LaneSet& lanes, Snapshot& snap) {
    for (const auto& lp : lanes) {
        Lane& l = *lp;
        SimulationSnapshot ms;
        try {
            ms = l.sim->snapshot();
        } catch (const std::exception& e) {
            return LaneFailure{shortMessage(e.what()), snap.info.t};
        }
        RecipeEdit re{l.sim->sampleIndex(), runParams(l.params)};
        re.snapshot = true;
        l.recipe.edits.push_back(std::move(re));
        snap.lanes.push_back(LaneSnapshot{std::move(ms), l.params, l.base, l.recipe, l.reversals, l.liftOffs, l.kpi,
                                          l.scenarioKpi, l.samples, l.markCount()});
    }
    return std::nullopt;
}

namespace {

void restoreLane(Lane& l, const LaneSnapshot& s, std::uint64_t runId) {
    l.sim->restore(s.sim);
    l.params = s.params;
    l.base = s.base;
    l.recipe = s.recipe;
    l.reversals = s.reversals;
    l.liftOffs = s.liftOffs;
    l.kpi = s.kpi;
    l.scenarioKpi = s.scenarioKpi;
    l.samples = s.samples;
    l.truncateHistory(s.markers);
    // the record of the new run id: the old rows up to the snapshot (copied, so the UI's maps of
    // the old files stay valid until it has switched)
    l.record->restart(runId, s.samples);
    const SignalRow st = l.pending.staticRow;
    l.pending = SimBatch{};
    l.pending.runId = runId;
    l.pending.lane = l.index;
    l.pending.dt = l.params[P::dt_out];
    l.pending.staticRow = st;
    l.pending.markers = l.history;
}

}  // namespace

void restoreLanes(LaneSet& lanes, const Snapshot& snap, std::uint64_t runId, const std::vector<ScenarioEvent>& events) {
    for (std::size_t i = 0; i < lanes.size(); ++i) {
        Lane& l = lanes[i];
        restoreLane(l, snap.lanes[i], runId);
        if (snap.events == events) continue;
        // the timeline was edited since: the future follows the current one
        l.sim->setEventSchedule(EventSchedule(events));
        RecipeEdit re{l.sim->sampleIndex(), runParams(l.params)};
        re.reschedule = true;
        re.events = events;
        l.recipe.edits.push_back(std::move(re));
    }
}

const Snapshot* SnapshotStore::find(int id) const {
    const auto it =
        std::find_if(snapshots_.begin(), snapshots_.end(), [&](const Snapshot& s) { return s.info.id == id; });
    return it == snapshots_.end() ? nullptr : &*it;
}

void SnapshotStore::backtrackTo(int id) {
    const Snapshot* target = find(id);
    if (target == nullptr) return;
    const double t = target->info.t;
    const auto later = [&](const Snapshot& s) { return s.info.t > t; };
    snapshots_.erase(std::find_if(snapshots_.begin(), snapshots_.end(), later), snapshots_.end());
}

std::vector<SnapshotInfo> SnapshotStore::infos() const {
    std::vector<SnapshotInfo> list;
    for (const Snapshot& s : snapshots_) list.push_back(s.info);
    return list;
}

}  // namespace heavelab::ui
