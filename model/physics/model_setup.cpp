// Resolution of Params into ModelConstants (depth formulas, static balance, feed-forward autotune,
// linear seal, Pade coefficients). See model_setup.h for equations.
#include "model/physics/model_setup.h"

#include <cmath>
#include <numbers>
#include <string>

#include "model/physics/feedforward.h"
#include "model/physics/vessel_rao.h"

namespace heavelab {
namespace {

double area(double d) { return std::numbers::pi * d * d / 4.0; }

std::string kN(double n) { return formatValue(std::round(n * 1e-3 * 1000.0) / 1000.0) + " kN"; }

}  // namespace

DepthQuantities calcDepthQuantities(const Params& p) {
    DepthQuantities d;
    const double dSea = p[P::D_sea];
    const double dDrill = p[P::D_drill];
    d.rhoMud = p.overrideOf(P::rho_mud).value_or((1.0 - p[P::B]) * p[P::rho_steel]);

    // BHA lengths, truncated if the hole is shorter than the BHA
    d.lenDc = std::min(p[P::L_dc], dDrill);
    d.lenHw = std::min(p[P::L_hw], dDrill - d.lenDc);
    d.lenDp = dDrill - d.lenDc - d.lenHw;

    const double ea = p[P::EA_string];
    d.k3 = p.overrideOf(P::k3).value_or(ea / dSea);
    d.k4 = p.overrideOf(P::k4).value_or(ea / dDrill);
    d.m3 = p.overrideOf(P::m3).value_or(p[P::mu_dp] * dSea);
    d.m4 = p.overrideOf(P::m4).value_or(p[P::mu_dp] * d.lenDp + p[P::mu_hw] * d.lenHw +
                                        p[P::mu_dc] * d.lenDc);
    const double cin = p[P::C_in];
    d.m5 = p.overrideOf(P::m5).value_or(cin * d.rhoMud * area(p[P::di_dp]) * dSea);
    d.m6 = p.overrideOf(P::m6).value_or(
        cin * d.rhoMud *
        (area(p[P::di_dp]) * d.lenDp + area(p[P::di_hw]) * d.lenHw + area(p[P::di_dc]) * d.lenDc));
    const double half = 0.5 * d.rhoMud * p[P::Cf_drag] * std::numbers::pi;
    d.F4 = p.overrideOf(P::F4).value_or(half * p[P::do_dp] * dSea);
    d.F5 = p.overrideOf(P::F5).value_or(
        half * (p[P::do_dp] * d.lenDp + p[P::do_hw] * d.lenHw + p[P::do_dc] * d.lenDc));
    d.c3 = p.overrideOf(P::c3).value_or(p[P::c_mud] * dSea);
    d.c4 = p.overrideOf(P::c4).value_or(p[P::c_mud] * dDrill);
    return d;
}

Balance calcBalance(const Params& p, const DepthQuantities& d) {
    Balance b;
    const double g = p[P::g];
    const double B = p[P::B];
    const double W = p[P::W_bit];
    const bool sub = p.flag(P::sub_on);
    const double mbsStar = sub ? p[P::m_bs] : 0.0;

    // 1-4: tensions from the bottom up (the static balance)
    b.T4 = B * (d.m4 + mbsStar) * g - W;
    if (b.T4 <= 0.0)
        throw BalanceError("cannot balance: the buoyed BHA weight B*(m4" +
                           std::string(sub ? " + m_bs" : "") + ")*g = " +
                           kN(B * (d.m4 + mbsStar) * g) +
                           " is not more than the requested bit weight W_bit = " + kN(W) +
                           " (lower-section tension T4 = " + kN(b.T4) +
                           " <= 0); reduce W_bit or lengthen the BHA (L_dc, L_hw, D_drill)");
    b.T3 = b.T4 + B * d.m3 * g;
    b.T2 = b.T3 + p[P::m2] * g;
    b.airForce0 = b.T2 + p[P::m1] * g;
    b.p0 = p.overrideOf(P::p0).value_or(b.airForce0 / p[P::A1]);

    // 5-7: positions (stretch below the datum), formation level
    b.x9 = -b.T2 / p[P::k2];
    b.x11 = b.x9 - b.T3 / d.k3;
    b.x13 = b.x11 - b.T4 / d.k4;
    b.bitPos = b.x13;
    if (sub) {
        b.subForce0 = W - B * p[P::m_bs] * g;
        b.x15 = b.x13 + (b.subForce0 - p[P::F_pre]) / p[P::k_bs];
        b.bitPos = b.x15;
    }
    b.yRef = b.bitPos + W / p[P::k6] + p[P::y_ref_offset];
    b.kAir = p[P::kappa] * b.p0 * p[P::A1] * p[P::A1] / p[P::V0];
    return b;
}

ModelConstants buildModelConstants(const Params& p) {
    p.validate();
    ModelConstants c;
    c.depth = calcDepthQuantities(p);
    c.bal = calcBalance(p, c.depth);
    const auto& d = c.depth;

    c.active = p.flag(P::active_on);
    c.sub = p.flag(P::sub_on);
    c.tau = p[P::tau_d];
    c.pade = c.active && c.tau > 0.0;
    c.g = p[P::g];
    c.B = p[P::B];
    c.A1 = p[P::A1];
    c.V0 = p[P::V0];
    c.kappa = p[P::kappa];
    c.p0 = c.bal.p0;
    c.m1 = p[P::m1];
    c.F1 = p[P::F1];
    c.c1 = p[P::c1];
    if (p.flag(P::linear_seal)) {
        // equal energy per cycle for a sinusoidal stroke of amplitude X at omega (the linear seal)
        // X: the vessel's heave amplitude |H(omega)| heave_amp (heave_amp without a vessel)
        const double omega = 2.0 * std::numbers::pi / p[P::heave_T];
        const VesselRao* rao = p.vesselRao();
        const double amp = rao != nullptr ? raoAt(*rao, omega).amp * p[P::heave_amp] : p[P::heave_amp];
        if (amp <= 0.0)
            throw std::invalid_argument(
                "linear_seal = 1 needs a heave amplitude > 0 (heave_amp, and a vessel RAO above 0 "
                "at heave_T; the equivalent damping is 4*F1/(pi*omega*X))");
        c.c1 += 4.0 * c.F1 / (std::numbers::pi * omega * amp);
        c.F1 = 0.0;
    }
    c.k2 = p[P::k2];
    c.c2 = p[P::c2];
    c.m2 = p[P::m2];
    c.F3 = p[P::F3];
    c.kh = p[P::kh];
    c.ms = p[P::ms];
    c.frs = p[P::frs];
    c.ks1 = p[P::ks1];
    c.ks2 = p[P::ks2];
    c.ks3 = p[P::ks3];
    c.ks4 = p[P::ks4];
    c.sensorGain = p.flag(P::sensor_hold) ? 0.0 : p[P::sensor_gain];
    c.sensorBias = p.flag(P::sensor_hold) ? 0.0 : p[P::sensor_bias];
    c.sensorFault = c.sensorGain != 1.0 || c.sensorBias != 0.0;
    if (p.flag(P::ff_autotune)) {
        const FeedForwardGains ff = designFeedForward(p);
        c.ks2 = ff.ks2;
        c.ks3 = ff.ks3;
    }
    c.mp = p[P::mp];
    c.kp1 = p[P::kp1];
    c.kp2 = p[P::kp2];
    c.x3Hold = c.kp2 / c.kp1 * p[P::stroke_hold];
    c.frp = p[P::frp];
    c.padeA = c.tau / 2.0;
    c.padeB = c.tau * c.tau / 12.0;
    c.k6 = p[P::k6];
    c.c6 = p[P::c6];
    c.W = p[P::W_bit];
    c.yRef = c.bal.yRef;
    c.kbs = p[P::k_bs];
    c.Fbs = p[P::F_bs];
    c.mbs = p[P::m_bs];
    c.Fpre = p[P::F_pre];
    c.vEps = p[P::v_eps];
    c.strokeMax = p[P::stroke_max];
    c.capacity = p[P::capacity];
    c.invM1 = 1.0 / c.m1;
    c.invM2 = 1.0 / c.m2;
    c.invMUpper = 1.0 / (d.m3 + d.m5);
    c.invMLower = 1.0 / (d.m4 + d.m6);
    c.invMbs = 1.0 / c.mbs;
    return c;
}

StateArray equilibriumState(const ModelConstants& c, double heave0, double heaveVel0) {
    StateArray x{};
    x[kX1HeavePos] = heave0;
    x[kX2HeaveVel] = heaveVel0;
    x[kX9BlockPos] = c.bal.x9;
    x[kX11UpperPos] = c.bal.x11;
    x[kX13LowerPos] = c.bal.x13;
    x[kX15SubPos] = c.sub ? c.bal.x15 : 0.0;
    return x;
}

}  // namespace heavelab
