// Right-hand side, analytic Jacobian, witnesses and output signals; equations in dynamics.h.
#include "model/physics/dynamics.h"

#include <cmath>

namespace heavelab {
namespace {

struct BitState {
    double pos, vel;
};

BitState bitOf(const ModelConstants& c, const double* x) {
    return c.sub ? BitState{x[kX15SubPos], x[kX16SubVel]} : BitState{x[kX13LowerPos], x[kX14LowerVel]};
}

// Air-spring volume ratio V/V0 = 1 - (A1/V0)(x1 - x7).
double volumeRatio(const ModelConstants& c, const double* x) {
    return 1.0 - (c.A1 / c.V0) * (x[kX1HeavePos] - x[kX7CompPos]);
}

}  // namespace

int calcRhs(const ModelConstants& c, const HeaveInput& heave, double t, const double* x,
            double* xd) {
    return calcRhs(c, heave.eval(t), x, xd);
}

int calcRhs(const ModelConstants& c, const HeaveSample& heave, const double* x, double* xd) {
    const double ah = heave.zdd;

    // heave: acceleration is the single input
    xd[kX1HeavePos] = x[kX2HeaveVel];
    xd[kX2HeaveVel] = ah;

    double fAct = 0.0;
    if (c.active) {
        // swash-plate loop: integrator with washout, x3 ~ ks2 (x1 + ks3 x2); the washout
        // returns x3 to x3Hold (0 unless the active system holds a stroke, wob_setpoint.h)
        xd[kX3Swash] = x[kX4SwashRate];
        // the feed-forward sees the *measured* heave (docs/model.md, section "Heave-sensor
        // faults"): rate g z_h' + b, accel. g z_h''
        const double ffIn = c.sensorFault
                                ? c.sensorGain * (c.ks3 * ah + x[kX2HeaveVel]) + c.sensorBias
                                : c.ks3 * ah + x[kX2HeaveVel];
        xd[kX4SwashRate] = (c.ks1 * (c.ks2 * ffIn - c.ks4 * (x[kX3Swash] - c.x3Hold)) -
                            c.frs * x[kX4SwashRate]) / c.ms;
        // hydraulic-line delay, Pade(2,2); u_p = x3 - tau z2
        double up = x[kX3Swash];
        if (c.pade) {
            xd[kZ1Pade] = x[kZ2Pade];
            xd[kZ2Pade] = (x[kX3Swash] - x[kZ1Pade] - c.padeA * x[kZ2Pade]) / c.padeB;
            up -= c.tau * x[kZ2Pade];
        } else {
            xd[kZ1Pade] = xd[kZ2Pade] = 0.0;
        }
        // pump/actuator position follower, quadratic loss opposes flow (T2)
        const double v6 = x[kX6ActVel];
        xd[kX5ActPos] = v6;
        xd[kX6ActVel] = (c.kp1 * up - c.kp2 * x[kX5ActPos] - c.frp * v6 * std::abs(v6)) / c.mp;
        // hydraulic linkage (T7, T8)
        fAct = c.kh * (x[kX1HeavePos] + x[kX5ActPos] - x[kX7CompPos]);
    } else {
        // passive: actuator bypassed, its states frozen
        for (int i : {kX3Swash, kX4SwashRate, kX5ActPos, kX6ActVel, kZ1Pade, kZ2Pade}) xd[i] = 0.0;
    }

    // air spring: polytropic gas, volume falls as the cylinder retracts (x1 - x7 > 0)
    const double vr = volumeRatio(c, x);
    if (!(vr > 0.0)) return 1;  // gas volume exhausted: ask CVODE for a smaller step
    const double fAir = c.p0 * c.A1 * std::pow(vr, -c.kappa);
    // seal Coulomb (regularised) + HP air-line viscous friction, on cylinder-rod velocity (D1)
    const double vSeal = x[kX2HeaveVel] - x[kX8CompVel];
    const double fSeal = c.F1 * std::tanh(vSeal / c.vEps) + c.c1 * vSeal;
    // wire rope with internal damping (D2)
    const double t2 = c.k2 * (x[kX7CompPos] - x[kX9BlockPos]) + c.c2 * (x[kX8CompVel] - x[kX10BlockVel]);
    // guide-dolly friction against the derrick (moves with the vessel)
    const double fBlk = c.F3 * std::tanh((x[kX2HeaveVel] - x[kX10BlockVel]) / c.vEps);
    // string sections (T9: k3 = sea-depth section, k4 = drilled section)
    const double t3 = c.depth.k3 * (x[kX9BlockPos] - x[kX11UpperPos]);
    const double t4 = c.depth.k4 * (x[kX11UpperPos] - x[kX13LowerPos]);
    // mud drag opposes absolute velocity (T3), plus linear damping (D3)
    const double v12 = x[kX12UpperVel];
    const double v14 = x[kX14LowerVel];
    const double d3 = c.depth.F4 * v12 * std::abs(v12) + c.depth.c3 * v12;
    const double d4 = c.depth.F5 * v14 * std::abs(v14) + c.depth.c4 * v14;
    // unilateral formation contact at the bit (T4, D4)
    const BitState bit = bitOf(c, x);
    const double fc = contactForce(c, c.yRef - bit.pos, bit.vel);

    double fBottom = fc;
    if (c.sub) {
        // gas-spring sub: pushes the bit down and the string up (T5, T6)
        const double fSub = c.Fpre + c.kbs * (x[kX15SubPos] - x[kX13LowerPos]) +
                            c.Fbs * (x[kX16SubVel] - x[kX14LowerVel]);
        fBottom = fSub;
        xd[kX15SubPos] = x[kX16SubVel];
        xd[kX16SubVel] = (-fSub + fc - c.B * c.mbs * c.g) * c.invMbs;
    } else {
        xd[kX15SubPos] = xd[kX16SubVel] = 0.0;
    }

    // mass equations; buoyancy on steel only, m1 and m2 in air
    xd[kX7CompPos] = x[kX8CompVel];
    xd[kX8CompVel] = (fAct + fAir + fSeal - t2 - c.m1 * c.g) * c.invM1;
    xd[kX9BlockPos] = x[kX10BlockVel];
    xd[kX10BlockVel] = (t2 - t3 + fBlk - c.m2 * c.g) * c.invM2;
    xd[kX11UpperPos] = v12;
    xd[kX12UpperVel] = (t3 - t4 - d3 - c.B * c.depth.m3 * c.g) * c.invMUpper;
    xd[kX13LowerPos] = v14;
    xd[kX14LowerVel] = (t4 + fBottom - d4 - c.B * c.depth.m4 * c.g) * c.invMLower;

    for (std::size_t i = 0; i < kStateSize; ++i)
        if (!std::isfinite(xd[i])) return -1;
    return 0;
}

void calcJacobian(const ModelConstants& c, const double* x, double* jac) {
    constexpr int n = static_cast<int>(kStateSize);
    for (int i = 0; i < n * n; ++i) jac[i] = 0.0;
    // J(row, col) = d f_row / d x_col, column-major
    auto J = [jac](int row, int col) -> double& { return jac[col * n + row]; };

    J(kX1HeavePos, kX2HeaveVel) = 1.0;
    if (c.active) {
        J(kX3Swash, kX4SwashRate) = 1.0;
        J(kX4SwashRate, kX2HeaveVel) = c.sensorFault ? c.ks1 * c.ks2 * c.sensorGain / c.ms
                                                     : c.ks1 * c.ks2 / c.ms;
        J(kX4SwashRate, kX3Swash) = -c.ks1 * c.ks4 / c.ms;
        J(kX4SwashRate, kX4SwashRate) = -c.frs / c.ms;
        J(kX5ActPos, kX6ActVel) = 1.0;
        J(kX6ActVel, kX3Swash) = c.kp1 / c.mp;
        J(kX6ActVel, kX5ActPos) = -c.kp2 / c.mp;
        J(kX6ActVel, kX6ActVel) = -2.0 * c.frp * std::abs(x[kX6ActVel]) / c.mp;
        if (c.pade) {
            J(kZ1Pade, kZ2Pade) = 1.0;
            J(kZ2Pade, kX3Swash) = 1.0 / c.padeB;
            J(kZ2Pade, kZ1Pade) = -1.0 / c.padeB;
            J(kZ2Pade, kZ2Pade) = -c.padeA / c.padeB;
            J(kX6ActVel, kZ2Pade) = -c.kp1 * c.tau / c.mp;
        }
        J(kX8CompVel, kX1HeavePos) += c.kh * c.invM1;
        J(kX8CompVel, kX5ActPos) += c.kh * c.invM1;
        J(kX8CompVel, kX7CompPos) -= c.kh * c.invM1;
    }

    // compensator row: air spring slope, seal friction slope, rope
    const double vr = volumeRatio(c, x);
    if (vr > 0.0) {
        const double kAir = c.kappa * c.p0 * c.A1 * (c.A1 / c.V0) * std::pow(vr, -c.kappa - 1.0);
        J(kX8CompVel, kX1HeavePos) += kAir * c.invM1;
        J(kX8CompVel, kX7CompPos) -= kAir * c.invM1;
    }
    const double th1 = std::tanh((x[kX2HeaveVel] - x[kX8CompVel]) / c.vEps);
    const double s1 = c.F1 * (1.0 - th1 * th1) / c.vEps + c.c1;
    J(kX8CompVel, kX2HeaveVel) += s1 * c.invM1;
    J(kX8CompVel, kX8CompVel) -= s1 * c.invM1;
    J(kX8CompVel, kX7CompPos) -= c.k2 * c.invM1;
    J(kX8CompVel, kX9BlockPos) += c.k2 * c.invM1;
    J(kX8CompVel, kX8CompVel) -= c.c2 * c.invM1;
    J(kX8CompVel, kX10BlockVel) += c.c2 * c.invM1;
    J(kX7CompPos, kX8CompVel) = 1.0;

    // travelling block row
    const double th3 = std::tanh((x[kX2HeaveVel] - x[kX10BlockVel]) / c.vEps);
    const double s3 = c.F3 * (1.0 - th3 * th3) / c.vEps;
    J(kX9BlockPos, kX10BlockVel) = 1.0;
    J(kX10BlockVel, kX7CompPos) = c.k2 * c.invM2;
    J(kX10BlockVel, kX8CompVel) = c.c2 * c.invM2;
    J(kX10BlockVel, kX9BlockPos) = (-c.k2 - c.depth.k3) * c.invM2;
    J(kX10BlockVel, kX10BlockVel) = (-c.c2 - s3) * c.invM2;
    J(kX10BlockVel, kX11UpperPos) = c.depth.k3 * c.invM2;
    J(kX10BlockVel, kX2HeaveVel) = s3 * c.invM2;

    // upper lump row
    J(kX11UpperPos, kX12UpperVel) = 1.0;
    J(kX12UpperVel, kX9BlockPos) = c.depth.k3 * c.invMUpper;
    J(kX12UpperVel, kX11UpperPos) = (-c.depth.k3 - c.depth.k4) * c.invMUpper;
    J(kX12UpperVel, kX13LowerPos) = c.depth.k4 * c.invMUpper;
    J(kX12UpperVel, kX12UpperVel) =
        -(2.0 * c.depth.F4 * std::abs(x[kX12UpperVel]) + c.depth.c3) * c.invMUpper;

    // lower lump row
    J(kX13LowerPos, kX14LowerVel) = 1.0;
    J(kX14LowerVel, kX11UpperPos) = c.depth.k4 * c.invMLower;
    J(kX14LowerVel, kX13LowerPos) = -c.depth.k4 * c.invMLower;
    J(kX14LowerVel, kX14LowerVel) =
        -(2.0 * c.depth.F5 * std::abs(x[kX14LowerVel]) + c.depth.c4) * c.invMLower;

    // contact slope (only where F_c > 0)
    const int bp = c.sub ? kX15SubPos : kX13LowerPos;
    const int bv = c.sub ? kX16SubVel : kX14LowerVel;
    const double pen = c.yRef - x[bp];
    const bool contact = pen > 0.0 && c.k6 * pen - c.c6 * x[bv] > 0.0;
    if (c.sub) {
        J(kX14LowerVel, kX15SubPos) += c.kbs * c.invMLower;
        J(kX14LowerVel, kX13LowerPos) -= c.kbs * c.invMLower;
        J(kX14LowerVel, kX16SubVel) += c.Fbs * c.invMLower;
        J(kX14LowerVel, kX14LowerVel) -= c.Fbs * c.invMLower;
        J(kX15SubPos, kX16SubVel) = 1.0;
        J(kX16SubVel, kX15SubPos) = -c.kbs * c.invMbs;
        J(kX16SubVel, kX13LowerPos) = c.kbs * c.invMbs;
        J(kX16SubVel, kX16SubVel) = -c.Fbs * c.invMbs;
        J(kX16SubVel, kX14LowerVel) = c.Fbs * c.invMbs;
        if (contact) {
            J(kX16SubVel, kX15SubPos) -= c.k6 * c.invMbs;
            J(kX16SubVel, kX16SubVel) -= c.c6 * c.invMbs;
        }
    } else if (contact) {
        J(kX14LowerVel, kX13LowerPos) -= c.k6 * c.invMLower;
        J(kX14LowerVel, kX14LowerVel) -= c.c6 * c.invMLower;
    }
}

void calcWitnesses(const ModelConstants& c, const double* x, double* g) {
    const BitState bit = bitOf(c, x);
    const double pen = c.yRef - bit.pos;
    g[0] = pen;
    g[1] = c.k6 * pen - c.c6 * bit.vel;
}

Signals calcSignals(const ModelConstants& c, const double* x) {
    Signals s;
    const BitState bit = bitOf(c, x);
    s.bitPos = bit.pos;
    s.bitVel = bit.vel;
    s.bitLoad = contactForce(c, c.yRef - bit.pos, bit.vel);
    s.ropeLoad = c.k2 * (x[kX7CompPos] - x[kX9BlockPos]) + c.c2 * (x[kX8CompVel] - x[kX10BlockVel]);
    s.stroke = x[kX7CompPos] - x[kX1HeavePos];
    s.actForce = c.active ? c.kh * (x[kX1HeavePos] + x[kX5ActPos] - x[kX7CompPos]) : 0.0;
    s.hookLoad = c.depth.k3 * (x[kX9BlockPos] - x[kX11UpperPos]);
    s.lowerTension = c.depth.k4 * (x[kX11UpperPos] - x[kX13LowerPos]);
    if (c.sub) {
        s.subZ = x[kX15SubPos] - x[kX13LowerPos];
        s.subForce = c.Fpre + c.kbs * s.subZ + c.Fbs * (x[kX16SubVel] - x[kX14LowerVel]);
        s.sub = x[kX15SubPos];
    }
    const double vr = volumeRatio(c, x);
    s.airForce = vr > 0.0 ? c.p0 * c.A1 * std::pow(vr, -c.kappa) : 0.0;
    s.airPressure = s.airForce / c.A1;
    s.heave = x[kX1HeavePos];
    s.comp = x[kX7CompPos];
    s.block = x[kX9BlockPos];
    s.upper = x[kX11UpperPos];
    s.lower = x[kX13LowerPos];
    return s;
}

double calcMechanicalEnergy(const ModelConstants& c, const double* x) {
    const auto& d = c.depth;
    auto sq = [](double v) { return v * v; };
    double e = 0.5 * (c.m1 * sq(x[kX8CompVel]) + c.m2 * sq(x[kX10BlockVel]) +
                      (d.m3 + d.m5) * sq(x[kX12UpperVel]) + (d.m4 + d.m6) * sq(x[kX14LowerVel]));
    e += 0.5 * (c.k2 * sq(x[kX7CompPos] - x[kX9BlockPos]) + d.k3 * sq(x[kX9BlockPos] - x[kX11UpperPos]) +
                d.k4 * sq(x[kX11UpperPos] - x[kX13LowerPos]));
    if (c.active) e += 0.5 * c.kh * sq(x[kX1HeavePos] + x[kX5ActPos] - x[kX7CompPos]);
    // polytropic gas: U = p0 V0 (V/V0)^(1 - kappa) / (kappa - 1), so -dU/dx7 = F_air
    e += c.p0 * c.V0 * std::pow(volumeRatio(c, x), 1.0 - c.kappa) / (c.kappa - 1.0);
    e += c.g * (c.m1 * x[kX7CompPos] + c.m2 * x[kX9BlockPos] + c.B * d.m3 * x[kX11UpperPos] +
                c.B * d.m4 * x[kX13LowerPos]);
    if (c.sub) {
        const double z = x[kX15SubPos] - x[kX13LowerPos];
        e += 0.5 * c.mbs * sq(x[kX16SubVel]) + c.Fpre * z + 0.5 * c.kbs * z * z +
             c.g * c.B * c.mbs * x[kX15SubPos];
    }
    const BitState bit = bitOf(c, x);
    const double pen = c.yRef - bit.pos;
    if (pen > 0.0) e += 0.5 * c.k6 * pen * pen;
    return e;
}

}  // namespace heavelab
