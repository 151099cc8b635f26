// Continued live edits (Simulation::setParams, timed events): what an edit that does not move
// the static balance does to the state and the solver, without restarting the run at t = 0.
#pragma once

#include "model/physics/model_setup.h"
#include "model/physics/params.h"
#include "model/physics/state.h"
#include "model/solver/cvode_integrator.h"

namespace heavelab {

// True if an edit from a to b changes the sea (then it is cross-faded, heave.h).
bool anyHeaveKeyChanged(const Params& a, const Params& b);
// True if an edit changes rtol, atol or max_step (then CVODE is set up afresh).
bool solverSettingsChanged(const Params& a, const Params& b);
IntegratorSettings settingsOf(const Params& p);

// The state x at the edit instant adapted from constants `from` to `to`: the actuator chain
// engaged bumplessly when the active system is switched on, zeroed when it is off, the Pade
// delay line started in its ramp steady state when it is switched on, zeroed when it is off.
void adaptStateToEdit(const ModelConstants& from, const ModelConstants& to, StateArray& x);

// An edit that changes the gas volume V0 mid-run (the air bank valved off, or on again) traps
// the gas at its present pressure: the mid-stroke pressure p0' of the new volume that keeps the
// air force at the present stroke s = x1 - x7 unchanged,
//   p0 (1 - A1 s/V0)^-kappa = p0' (1 - A1 s/V0')^-kappa'                          (Pa)
// from the constants in force (`from`, possibly trapped already) to the edited ones (`to`).
// Throws std::invalid_argument if the new volume holds no gas at that stroke (V0' <= A1 s).
double trappedGasPressure(const ModelConstants& from, const ModelConstants& to, const StateArray& x);
// c with the mid-stroke gas pressure p0 (Pa) and the air-spring stiffness k_air it gives.
void setGasPressure(ModelConstants& c, double p0);

}  // namespace heavelab
