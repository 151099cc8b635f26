// Static bit load, trim and mode-switch rules (equations in wob_setpoint.h).
#include "model/training/wob_setpoint.h"

#include <cmath>
#include <stdexcept>

namespace heavelab {
namespace {

// The compensator's static force balance f(u) = a kh (s_h - u) + dF_air(u) + rest, with rest =
// k_c (y - u) or the bit-load change; f falls strictly with u.
struct Balancer {
    const ModelConstants& c;
    double activeK;  // a kh
    double hold;     // s_h

    // N: the air force beyond the balance's; exactly 0 at u = 0 with the balance's pressure
    double airBeyond(double u) const {
        const double dA0 = (c.p0 - c.bal.airForce0 / c.A1) * c.A1;
        return dA0 + c.p0 * c.A1 * std::expm1(-c.kappa * std::log1p(c.A1 * u / c.V0));
    }
    double airSlope(double u) const {  // N/m, d(airBeyond)/du < 0
        return -c.kappa * c.p0 * c.A1 * (c.A1 / c.V0) * std::pow(1.0 + c.A1 * u / c.V0, -c.kappa - 1.0);
    }
    // The root u of activeK (hold - u) + airBeyond(u) + r0 - r1 u = 0 (r1 >= 0).
    double solve(double r0, double r1, double u0) const {
        const double uMin = -c.V0 / c.A1;  // no gas left below it
        double u = u0 > uMin ? u0 : 0.5 * uMin;
        for (int i = 0; i < 100; ++i) {
            const double f = activeK * (hold - u) + airBeyond(u) + r0 - r1 * u;
            const double df = -activeK + airSlope(u) - r1;
            double next = u - f / df;
            if (!(next > uMin)) next = 0.5 * (u + uMin);  // keep the gas volume positive
            if (std::abs(next - u) <= 1e-15 * (1.0 + std::abs(u))) return next;
            u = next;
        }
        return u;
    }
};

Balancer balancerOf(const Params& p, const ModelConstants& c) {
    return {c, c.active ? c.kh : 0.0, p[P::stroke_hold]};
}

}  // namespace

double stringStiffness(const ModelConstants& c) {
    double compliance = 1.0 / c.k2 + 1.0 / c.depth.k3 + 1.0 / c.depth.k4 + 1.0 / c.k6;
    if (c.sub) compliance += 1.0 / c.kbs;
    return 1.0 / compliance;
}

double staticBitStiffness(const ModelConstants& c) {
    const double kComp = c.active ? c.kh + c.bal.kAir : c.bal.kAir;
    return 1.0 / (1.0 / kComp + 1.0 / stringStiffness(c));
}

StaticCompensator staticCompensator(const Params& p, const ModelConstants& c) {
    const Balancer b = balancerOf(p, c);
    const double kc = stringStiffness(c);
    const double y = p[P::y_ref_offset];
    // start: the linearised root
    const double u0 = (b.activeK * b.hold + b.airBeyond(0.0) + kc * y) / (b.activeK + c.bal.kAir + kc);
    StaticCompensator s;
    s.stroke = b.solve(kc * y, kc, u0);
    s.bitLoad = c.W + kc * (y - s.stroke);
    s.linkageForce = b.activeK * (b.hold - s.stroke);
    return s;
}

double wobSetpoint(const Params& p, const ModelConstants& c) { return staticCompensator(p, c).bitLoad; }

double trimForWob(const Params& p, const ModelConstants& c, double wob) {
    const Balancer b = balancerOf(p, c);
    const double dF = wob - c.W;
    // passive, the air force beyond the balance's falls at most to -F_air0 (no gas force left)
    if (b.activeK == 0.0 && !(dF < c.bal.airForce0))
        throw std::invalid_argument("a bit load of " + formatValue(wob * 1e-3) +
                                    " kN needs more than the whole hook load");
    const double kc = stringStiffness(c);
    const double u0 = (b.activeK * b.hold + b.airBeyond(0.0) + dF) / (b.activeK + c.bal.kAir);
    const double u = b.solve(dF, 0.0, u0);
    return u + dF / kc;
}

double pressureForWob(const Params& p, const ModelConstants& c, double wob) {
    const double dF = wob - c.W;
    const double u = p[P::y_ref_offset] - dF / stringStiffness(c);
    const double vr = 1.0 + c.A1 * u / c.V0;
    if (!(dF < c.bal.airForce0) || !(vr > 0.0))
        throw std::invalid_argument("a bit load of " + formatValue(wob * 1e-3) +
                                    " kN needs more than the whole hook load");
    return (c.bal.airForce0 - dF) / (c.A1 * std::pow(vr, -c.kappa));
}

double heldStrokeOnEngage(const Params& p, const ModelConstants& c) {
    if (c.active) return p[P::stroke_hold];
    return staticCompensator(p, c).stroke;
}

double takeOverPressure(const Params& p, const ModelConstants& c) {
    if (!c.active) return c.p0;
    const StaticCompensator s = staticCompensator(p, c);
    // the air force at u grows by the linkage's share: p0' A1 vr^-kappa = p0 A1 vr^-kappa + F_act
    const double shape = c.A1 * std::pow(1.0 + c.A1 * s.stroke / c.V0, -c.kappa);
    return c.p0 + s.linkageForce / shape;
}

}  // namespace heavelab
