// SnapshotStore: the snapshots of the current run, oldest first. One Snapshot holds everything
// the run's future depends on at its time: every lane's model state and bookkeeping (run recipe,
// detectors, KPI windows, marker count), the timeline in force, and lane A's console (feed and
// session log). Backtracking to a snapshot discards, in one place, every snapshot taken after its
// time: they belonged to the future that is given up. A restart at t = 0 discards them all.
// Thread: the worker's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "model/run/simulation.h"
#include "ui/session/console_session.h"
#include "ui/session/lane_set.h"
#include "ui/session/session_types.h"

namespace heavelab::ui {

// What a lane needs to continue exactly from a snapshot (the record itself is copied from the
// files at backtrack).
struct LaneSnapshot {
    SimulationSnapshot sim;
    Params params, base;
    RunRecipe recipe;
    StrokeReversalDetector reversals;
    LiftOffDetector liftOffs;
    KpiWindow kpi;
    ScenarioKpiWindow scenarioKpi;
    long samples = 0;
    std::size_t markers = 0;  // markers since the run began (Lane::markCount)
};

struct Snapshot {
    SnapshotInfo info;
    std::vector<ScenarioEvent> events;  // the timeline in force when it was taken
    std::vector<LaneSnapshot> lanes;
    ConsoleState console;
};

// Every lane's part of a snapshot into snap.lanes: Simulation::snapshot() re-initialises CVODE at
// the lane's time, so each lane's recipe records it too. A model that fails: its message.
std::optional<LaneFailure> captureLanes(LaneSet& lanes, Snapshot& snap);
// Every lane as it was at snap; the records restart as run runId with the rows up to snap. If
// the timeline was edited since (events differs from snap's), the future follows events.
void restoreLanes(LaneSet& lanes, const Snapshot& snap, std::uint64_t runId, const std::vector<ScenarioEvent>& events);

class SnapshotStore {
public:
    // The id the next snapshot gets (ids are never reused in a session).
    int takeId() { return nextId_++; }
    void add(Snapshot s) { snapshots_.push_back(std::move(s)); }
    const Snapshot* find(int id) const;
    // Keeps the snapshots up to snapshot id's time, drops the later ones.
    void backtrackTo(int id);
    void clear() { snapshots_.clear(); }
    std::size_t size() const { return snapshots_.size(); }
    std::vector<SnapshotInfo> infos() const;

private:
    std::vector<Snapshot> snapshots_;
    int nextId_ = 1;
};

}  // namespace heavelab::ui
