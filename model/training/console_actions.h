// A trainee's action at the driller's console as a timed event of the run. The action applies
// at a quiet output time t (Simulation::nextQuietEventTime), so the run with the action is the
// run of the same scenario with that event written into it ("by": "trainee"):
//
//   WOB setpoint W (N)   active: y_ref_offset <- trimForWob(p, W), the drill line slacked off or
//                        picked up until the static bit load is W; passive: p0 <- pressureForWob(p,
//                        W), the compensator's air pressure set for it (wob_setpoint.h; W_bit
//                        itself would re-balance the string)
//   active on / off      active_on <- 1 / 0, keeping the static stroke and bit load
//                        (wob_setpoint.h): on, stroke_hold <- heldStrokeOnEngage(p); off,
//                        p0 <- takeOverPressure(p), the air takes over the linkage's load
//   retune               ks2, ks3 <- designFeedForward(p): the feed-forward design rule for the
//                        present delay and sea (feedforward.h)
//
// p is the parameter set in force once the trainee's earlier actions not yet reached have
// applied (pendingParams), so two quick actions build on each other.
#pragma once

#include <string>
#include <vector>

#include "model/physics/params.h"
#include "model/run/events.h"

namespace heavelab {

enum class ConsoleActionKind { kSetWobSetpoint, kSetActive, kRetune };

struct ConsoleAction {
    ConsoleActionKind kind = ConsoleActionKind::kSetActive;
    double value = 0;  // N for the setpoint, 0/1 for active
};

// p with every event of pending later than t applied, in order.
Params pendingParams(Params p, const std::vector<ScenarioEvent>& pending, double t);

// The event the action becomes at time t on top of p: keys, values and a label
// ("trainee: WOB setpoint 12.5 kN"), by = kTrainee (the scorer's reactions count them).
// Throws std::invalid_argument if the rule cannot be evaluated for p.
ScenarioEvent consoleActionEvent(const Params& p, const ConsoleAction& action, double t);

// Throws std::invalid_argument unless e applied on top of p validates and continues the run
// ("it would move the static balance" otherwise).
void requireContinuesRun(const Params& p, const ScenarioEvent& e);

}  // namespace heavelab
