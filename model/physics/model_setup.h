// Resolution of a Params set into the constants the right-hand side uses:
//   depth-dependent quantities  k3 = EA/D_sea, k4 = EA/D_drill, m3..m6, F4, F5, c3, c4
//   static balancing            T4 = B(m4 + m_bs*)g - W, T3 = T4 + B m3 g,
//                               T2 = T3 + m2 g, p0 = (T2 + m1 g)/A1, positions, y_ref
//   feed-forward design rule    (ff_autotune = 1)
//   linear seal                 F1_eff = 0, c1_eff = c1 + 4 F1/(pi omega X)
//   Pade coefficients           a = tau/2, b = tau^2/12
// Units SI. Overrides of derivable keys replace the formulas (docs/model.md, sections
// "Depth-dependent quantities", "Static balance and initial state").
#pragma once

#include <stdexcept>

#include "model/physics/params.h"
#include "model/physics/state.h"

namespace heavelab {

// Depth-dependent quantities (after overrides).
struct DepthQuantities {
    double rhoMud = 0;                    // kg/m^3
    double lenDc = 0, lenHw = 0, lenDp = 0;  // truncated BHA lengths, m
    double k3 = 0, k4 = 0;                // N/m
    double m3 = 0, m4 = 0, m5 = 0, m6 = 0;  // kg
    double F4 = 0, F5 = 0;                // N s^2/m^2
    double c3 = 0, c4 = 0;                // N s/m
};

// Closed-form static balance.
struct Balance {
    double T2 = 0, T3 = 0, T4 = 0;        // N
    double airForce0 = 0;                 // F_air0, N
    double p0 = 0;                        // Pa (override if p0 given)
    double x9 = 0, x11 = 0, x13 = 0, x15 = 0;  // m (x15 = 0 without sub)
    double subForce0 = 0;                 // F_sub0, N
    double bitPos = 0;                    // x_b at equilibrium, m
    double yRef = 0;                      // formation surface, m
    double kAir = 0;                      // kappa p0 A1^2 / V0, N/m
};

// Thrown when the requested configuration cannot be balanced (e.g. BHA too light for W).
class BalanceError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// Everything the RHS needs, resolved once per parameter change.
struct ModelConstants {
    DepthQuantities depth;
    Balance bal;
    // switches
    bool active = true, sub = false, pade = false;
    // effective (post-option) values
    double g = 9.81, B = 0.777;
    double A1 = 0, V0 = 0, kappa = 0, p0 = 0, m1 = 0, F1 = 0, c1 = 0;
    double k2 = 0, c2 = 0, m2 = 0, F3 = 0;
    double kh = 0, ms = 0, frs = 0, ks1 = 0, ks2 = 0, ks3 = 0, ks4 = 0;
    // m: the swash signal the washout returns to, (kp2/kp1) stroke_hold, so that x5 -> stroke_hold
    double x3Hold = 0;
    // heave sensor of the feed-forward: measured rate = sensorGain z_h' + sensorBias,
    // measured acceleration = sensorGain z_h''; a dropout (hold) is gain 0 and bias 0. Only
    // when sensorFault is set does the RHS use them, so a healthy sensor is the old arithmetic.
    bool sensorFault = false;
    double sensorGain = 1, sensorBias = 0;
    double mp = 0, kp1 = 0, kp2 = 0, frp = 0;
    double padeA = 0, padeB = 0, tau = 0;
    double k6 = 0, c6 = 0, W = 0, yRef = 0;
    double kbs = 0, Fbs = 0, mbs = 0, Fpre = 0;
    double vEps = 1e-3;
    double strokeMax = 7.6, capacity = 4.41e6;  // plausibility warnings only
    // inverse masses (of the mass equations)
    double invM1 = 0, invM2 = 0, invMUpper = 0, invMLower = 0, invMbs = 0;
};

DepthQuantities calcDepthQuantities(const Params& p);
// Throws BalanceError naming the problem and the numbers (e.g. "T4 = -2.1 kN <= 0").
Balance calcBalance(const Params& p, const DepthQuantities& d);
// Validates p (Params::validate), then resolves everything. Throws std::invalid_argument.
ModelConstants buildModelConstants(const Params& p);
// Initial state at the static balance (with heave z_h(0), z_h'(0) supplied by the caller).
StateArray equilibriumState(const ModelConstants& c, double heave0, double heaveVel0);

}  // namespace heavelab
