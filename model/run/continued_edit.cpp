// Continued live edits (continued_edit.h). Switching the active system on mid-run puts the
// actuator chain in the steady state of a ramp at the current stroke rate r = x8 - x2, with the
// linkage unloaded (x1 + x5 = x7): nothing jumps, the feed-forward takes over within the swash
// time constant (~20 ms) and the washout (60 s) recentres the compensator.
#include "model/run/continued_edit.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace heavelab {
namespace {

void engageBumpless(const ModelConstants& c, StateArray& x) {
    const double r = x[kX8CompVel] - x[kX2HeaveVel];
    const double x5 = x[kX7CompPos] - x[kX1HeavePos];
    const double up = (c.kp2 * x5 + c.frp * r * std::abs(r)) / c.kp1;  // pump ramp balance
    x[kX5ActPos] = x5;
    x[kX6ActVel] = r;
    x[kX3Swash] = c.pade ? up + c.tau * r : up;  // u_p = x3 - tau z2 with z2 = r
    x[kX4SwashRate] = r;
    x[kZ2Pade] = c.pade ? r : 0.0;
    x[kZ1Pade] = c.pade ? x[kX3Swash] - c.padeA * r : 0.0;
}

}  // namespace

bool anyHeaveKeyChanged(const Params& a, const Params& b) {
    for (P k : {P::heave_type, P::vessel, P::heave_amp, P::heave_T, P::Hs, P::Tp, P::gamma,
                P::n_comp, P::w_min, P::w_max, P::seed})
        if (a[k] != b[k]) return true;
    for (const auto& f : pathParamTable())
        if (a.path(f.key) != b.path(f.key)) return true;
    return false;
}

bool solverSettingsChanged(const Params& a, const Params& b) {
    for (P k : {P::rtol, P::atol, P::max_step})
        if (a[k] != b[k]) return true;
    return false;
}

IntegratorSettings settingsOf(const Params& p) {
    IntegratorSettings s;
    s.rtol = p[P::rtol];
    s.atol = p[P::atol];
    s.maxStep = p[P::max_step];
    s.maxNumSteps = 100000;
    return s;
}

void adaptStateToEdit(const ModelConstants& from, const ModelConstants& to, StateArray& x) {
    if (to.active && !from.active) {
        engageBumpless(to, x);
    } else if (!to.active) {
        for (int i : {kX3Swash, kX4SwashRate, kX5ActPos, kX6ActVel, kZ1Pade, kZ2Pade}) x[i] = 0.0;
    } else if (to.pade && !from.pade) {
        // delay line starts in its ramp steady state: z2 = x3', z1 = x3 - a x3'
        x[kZ2Pade] = x[kX4SwashRate];
        x[kZ1Pade] = x[kX3Swash] - to.padeA * x[kX4SwashRate];
    }
    if (!to.pade) x[kZ1Pade] = x[kZ2Pade] = 0.0;
}

double trappedGasPressure(const ModelConstants& from, const ModelConstants& to, const StateArray& x) {
    const double s = x[kX1HeavePos] - x[kX7CompPos];
    const double before = 1.0 - from.A1 * s / from.V0;
    const double after = 1.0 - to.A1 * s / to.V0;
    if (!(after > 0.0))
        throw std::invalid_argument("V0 = " + formatValue(to.V0) + " m^3 holds no gas at the present stroke " +
                                    formatValue(s) + " m (V0 must exceed A1 * stroke)");
    const double present = from.p0 * std::pow(before, -from.kappa);  // Pa, the gas now
    return present * std::pow(after, to.kappa);
}

void setGasPressure(ModelConstants& c, double p0) {
    c.p0 = p0;
    c.bal.p0 = p0;
    c.bal.kAir = c.kappa * p0 * c.A1 * c.A1 / c.V0;
}

}  // namespace heavelab
