// The exercise's events in the live lanes, beyond what the model's schedule does by itself:
// mirroring an event the model applied into the lane's user-facing parameters (with its marker),
// and an instructor's "trigger now" — an event's keys applied to every lane at the last sample
// time, as an event (marker kEvent, not part of base: Reset undoes it), refused like an edit if
// a key would re-balance. Thread: the worker's.
#pragma once

#include <QString>

#include <optional>
#include <vector>

#include "model/run/events.h"
#include "ui/session/lane_set.h"

namespace heavelab::ui {

// After the model applied e at t: the lane's params follow it (t_end stays the user's) and the
// charts get its marker. Returns the report for the UI.
ParamsReport mirrorScheduledEvent(Lane& lane, const ScenarioEvent& e, double t);

struct TriggerResult {
    std::optional<ParamsReport> refused;  // nothing applied
    std::optional<LaneFailure> failure;   // a model failed while applying: the run fails
    std::vector<ParamsReport> applied;    // one per lane applied (before any failure)
};

// The time a new event is proposed at (s): 10 s ahead of now on a whole second, moved on by whole
// seconds while an event of the timeline lies within 1 s of it, and never beyond tEnd (the
// exercise's t_end, where an event is last allowed).
double nextFreeEventTime(double now, double tEnd, const std::vector<ScenarioEvent>& events);

// e's keys at time t (e.t is ignored) on every lane: each lane's recipe gets the edit.
TriggerResult triggerOnLanes(LaneSet& lanes, ScenarioEvent e, double t);

}  // namespace heavelab::ui
