// The WOB setpoint as a live quantity. The bit weight W_bit is what the string is
// balanced for; changing it restarts the run. What a driller changes live is the drill
// line: slacking off or picking up moves the string relative to the formation, which in the model
// is the formation trim y_ref_offset (y_ref = x_b + W/k6 + y_ref_offset). At the
// static equilibrium (vessel still, no friction) the bit load is then
//
//   W_static = W_bit + k_static * y_ref_offset                                     (N)
//   1/k_static = 1/k_comp + 1/k2 + 1/k3 + 1/k4 + 1/k6 (+ 1/k_bs with the sub)     (m/N)
//   k_comp = k_h + k_air (active: the actuator holds the rod, x5 = 0 with no heave)
//   k_comp = k_air       (passive: the air spring alone), k_air = kappa p0 A1^2 / V0
//
// (the static balance's chain, compensator in series). wobSetpoint() is W_static: the setpoint a
// slack-off / pick-up control sets, and the centre of the scoring band (scoring.h) unless the
// exercise fixes one.
#pragma once

#include "model/physics/model_setup.h"
#include "model/physics/params.h"

namespace heavelab {

// N/m: static stiffness from the drill line (y_ref_offset) to the bit load, above.
double staticBitStiffness(const ModelConstants& c);
// N: the static bit load the parameters set, W_bit + k_static * y_ref_offset.
double wobSetpoint(const Params& p, const ModelConstants& c);
// The y_ref_offset (m) that sets the static bit load to wob (N), others unchanged.
double trimForWob(const Params& p, const ModelConstants& c, double wob);

}  // namespace heavelab
