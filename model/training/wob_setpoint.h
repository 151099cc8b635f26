// The WOB setpoint as a live quantity, and what a mode switch of the compensator does to it.
//
// W_bit is what the string is balanced for; changing it restarts the run. What a driller changes
// live is the drill line: slacking off or picking up moves the string relative to the formation,
// which in the model is the formation trim y = y_ref_offset (y_ref = x_b + W/k6 + y). The static
// state (vessel still at x1 = 0, no friction, bit on bottom) is one equation in the compensator's
// stroke u = x7 - x1 (m, positive = compensator up):
//
//   a kh (s_h - u) + dF_air(u) + k_c (y - u) = 0                                      (N)
//   dF_air(u) = p0 A1 (1 + A1 u/V0)^-kappa - F_air0     (the air force beyond the balance's)
//   1/k_c = 1/k2 + 1/k3 + 1/k4 + 1/k6 (+ 1/k_bs with the sub)           (the string below it)
//   W_static = W_bit + k_c (y - u)                                         (the bit load, N)
//
// with a = 1 when active (the actuator holds the rod end at x1 + s_h, s_h = stroke_hold: the
// washout returns x5 to it), a = 0 when passive, and p0 the gas pressure in force. The left side
// falls strictly with u, so the root is unique; it is found by Newton's method. Linearised at the
// balance, W_static = W_bit + k_static y with 1/k_static = 1/(a kh + k_air) + 1/k_c.
//
// A mode switch keeps the static stroke and bit load where they are, so the setpoint the driller
// chose is what the rig holds in both modes:
//   passive -> active: s_h = the static stroke u the passive compensator stands at (the linkage
//                      is then unloaded at that stroke; heldStrokeOnEngage)
//   active -> passive: the air takes over the linkage's static force kh (s_h - u): p0 is set
//                      so that the air spring alone carries it at u (takeOverPressure), as a
//                      driller sets the compensator pressure for the weight before going passive.
// wobSetpoint() is W_static: what a slack-off / pick-up control sets (the drill line when active,
// the compensator's air pressure when passive, as on a rig: the soft air spring takes up any
// drill line fed off), and the centre of the scoring band (scoring.h) unless the exercise fixes one.
#pragma once

#include "model/physics/model_setup.h"
#include "model/physics/params.h"

namespace heavelab {

// N/m: the string's static stiffness k_c from the compensator to the formation, above.
double stringStiffness(const ModelConstants& c);
// N/m: static stiffness from the drill line (y_ref_offset) to the bit load at the balance.
double staticBitStiffness(const ModelConstants& c);

struct StaticCompensator {
    double stroke = 0;        // u, m
    double bitLoad = 0;       // W_static, N
    double linkageForce = 0;  // kh (s_h - u) when active, else 0, N
};
// The static state the parameters p (y_ref_offset, stroke_hold) and constants c set, above.
StaticCompensator staticCompensator(const Params& p, const ModelConstants& c);
// N: the static bit load the parameters set.
double wobSetpoint(const Params& p, const ModelConstants& c);
// The y_ref_offset (m) that sets the static bit load to wob (N), others unchanged.
// Throws std::invalid_argument if no stroke carries it (a slack-off beyond the hook load).
double trimForWob(const Params& p, const ModelConstants& c, double wob);
// Pa: the mid-stroke pressure p0 that sets the static bit load to wob (N) with the passive
// compensator, the drill line unchanged: the bit load W_bit + k_c (y - u) = wob fixes the stroke
// u, and the air then carries the rest, p0' A1 (1 + A1 u/V0)^-kappa = F_air0 - (wob - W_bit).
// Throws std::invalid_argument if the air cannot (a bit load beyond the hook load).
double pressureForWob(const Params& p, const ModelConstants& c, double wob);
// m: the stroke_hold that engages the active system where the passive compensator stands.
double heldStrokeOnEngage(const Params& p, const ModelConstants& c);
// Pa: the mid-stroke pressure p0 with which the air alone carries the active static load.
double takeOverPressure(const Params& p, const ModelConstants& c);

}  // namespace heavelab
