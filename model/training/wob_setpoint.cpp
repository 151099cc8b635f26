// Static bit-load setpoint from the drill-line trim (formulas in wob_setpoint.h).
#include "model/training/wob_setpoint.h"

namespace heavelab {

double staticBitStiffness(const ModelConstants& c) {
    const double kComp = c.active ? c.kh + c.bal.kAir : c.bal.kAir;
    double compliance = 1.0 / kComp + 1.0 / c.k2 + 1.0 / c.depth.k3 + 1.0 / c.depth.k4 + 1.0 / c.k6;
    if (c.sub) compliance += 1.0 / c.kbs;
    return 1.0 / compliance;
}

double wobSetpoint(const Params& p, const ModelConstants& c) {
    return c.W + staticBitStiffness(c) * p[P::y_ref_offset];
}

double trimForWob(const Params& /*p*/, const ModelConstants& c, double wob) {
    return (wob - c.W) / staticBitStiffness(c);
}

}  // namespace heavelab
