// SimulationState: the mutable state of one Simulation run, everything its future depends on, by
// value (the System/Context split: Simulation holds the solver and the equations, this holds
// the run). A snapshot is a plain copy of it and restore assigns it back, so a field added here
// is snapshotted and restored without a line of copying code.
//
// CVODE's step history is deliberately not in it (it cannot be copied): Simulation::snapshot()
// re-initialises CVODE at the snapshot time in the original run too, so the original and every
// restored copy continue from the same fresh solver start with bit-identical state, hence
// bit-identical samples (docs/model.md, "Snapshots"). Copyable across threads (a value type like Params).
#pragma once

#include <optional>

#include "model/physics/heave.h"
#include "model/physics/model_setup.h"
#include "model/physics/params.h"
#include "model/physics/state.h"
#include "model/run/events.h"

namespace heavelab {

struct SimulationState {
    Params params;
    ModelConstants constants;  // resolved from params (model_setup.h)
    HeaveInput heave;          // the sea, with its cross-fade layers
    StateArray x{};            // state at t (x1, x2 the analytic heave)
    double t = 0;              // s, time of the last emitted sample
    long k = -1;               // index of the last emitted sample (-1: nothing emitted yet)
    bool contact = true;       // bit on bottom at t
    bool failed = false;       // a solver failure or non-finite state stopped the run
    // Pa: the mid-stroke pressure of gas trapped by a continued change of V0 (continued_edit.h),
    // in force until p0 is set or the run restarts; empty: p0 as the balance gives it
    std::optional<double> trappedP0;
    EventSchedule schedule;    // timed events with their cursor: those not yet applied are pending
    long roots = 0, liftOffs = 0, touchDowns = 0, reinits = 0;  // SolverStats counters
    // contact-chattering guard: roots counted in the simulated second from rootWindowStart
    long rootsThisSecond = 0;
    double rootWindowStart = 0;
};

}  // namespace heavelab
