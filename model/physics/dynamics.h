// Right-hand side of the drill-string / active-heave-compensator model: paper eq. (11) with the
// corrections T1-T8 and the additions D1-D8 of docs/model.md ("Corrections to the paper",
// "Additions to the paper").
//
//   heave            x1' = x2, x2' = a_h(t)
//   swash            x3' = x4, x4' = [ks1 (ks2 (ks3 a_h + x2) - ks4 (x3 - x3h)) - frs x4]/ms
//                    x3h = (kp2/kp1) stroke_hold: the stroke the washout returns to       (D9)
//                    with a faulty heave sensor: (ks3 a_h + x2) -> g (ks3 a_h + x2) + b
//                    (g = sensor_gain, b = sensor_bias in m/s; hold: g = b = 0)
//   Pade             z1' = z2, z2' = (x3 - z1 - a z2)/b, u_p = x3 - tau z2   (a = tau/2, b = tau^2/12)
//   pump             x5' = x6, x6' = [kp1 u_p - kp2 x5 - frp x6|x6|]/mp                (T2)
//   forces           F_act = active k_h (x1 + x5 - x7)                                  (T7, T8)
//                    F_air = p0 A1 [1 - (A1/V0)(x1 - x7)]^-kappa
//                    F_seal = F1 tanh((x2 - x8)/v_eps) + c1 (x2 - x8)                   (D1, D8)
//                    T2 = k2 (x7 - x9) + c2 (x8 - x10)                                  (D2)
//                    F_blk = F3 tanh((x2 - x10)/v_eps)
//                    T3 = k3 (x9 - x11), T4 = k4 (x11 - x13)                            (T9)
//                    D3 = F4 x12|x12| + c3 x12, D4 = F5 x14|x14| + c4 x14               (T3, D3)
//                    F_sub = F_pre + k_bs (x15 - x13) + F_bs (x16 - x14)                (T5, T6)
//                    F_c = max(0, k6 d - c6 v_b) if d = y_ref - x_b > 0, else 0          (T4, D4)
//   masses           m1 x8'  = F_act + F_air + F_seal - T2 - m1 g
//                    m2 x10' = T2 - T3 + F_blk - m2 g
//                    (m3 + m5) x12' = T3 - T4 - D3 - B m3 g
//                    (m4 + m6) x14' = T4 + F_bottom - D4 - B m4 g   (F_bottom = F_c or F_sub)
//                    m_bs x16' = -F_sub + F_c - B m_bs g           (sub fitted)
// States of switched-off options are frozen (zero derivative). Units SI (m, s, kg, N).
#pragma once

#include "model/physics/heave.h"
#include "model/physics/model_setup.h"
#include "model/physics/signals.h"
#include "model/physics/state.h"

namespace heavelab {

inline constexpr int kWitnessCount = 2;  // bit penetration d, contact-force argument k6 d - c6 v_b

// Bit contact force F_c (N), from penetration d (m) and bit velocity v_b (m/s).
inline double contactForce(const ModelConstants& c, double penetration, double bitVel) {
    if (penetration <= 0.0) return 0.0;
    const double f = c.k6 * penetration - c.c6 * bitVel;
    return f > 0.0 ? f : 0.0;
}

// xdot = f(t, x). Returns 0 on success, 1 (recoverable) if the air volume is not positive,
// -1 if the result is not finite. x and xdot have kStateSize entries.
int calcRhs(const ModelConstants& c, const HeaveInput& heave, double t, const double* x,
            double* xdot);
// The same with the heave input already evaluated at t (only its acceleration is used here).
int calcRhs(const ModelConstants& c, const HeaveSample& heave, const double* x, double* xdot);
// Analytic Jacobian df/dx, column-major kStateSize x kStateSize (CVODE dense/Eigen layout).
void calcJacobian(const ModelConstants& c, const double* x, double* jac);
// Witness (root) functions: g[0] = y_ref - x_b, g[1] = k6 (y_ref - x_b) - c6 v_b.
void calcWitnesses(const ModelConstants& c, const double* x, double* g);
// The output signals (docs/signals-and-faults.md) at one state.
Signals calcSignals(const ModelConstants& c, const double* x);
// Total mechanical energy of the chain relative to the datum (kinetic + spring + gas + gravity),
// J. Used by the energy-balance tests; heave must be off (x1 = x2 = 0) for it to be conserved.
double calcMechanicalEnergy(const ModelConstants& c, const double* x);

}  // namespace heavelab
