// Right-hand side identities: equilibrium, analytic Jacobian vs finite differences, energy.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "model/physics/dynamics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {

Params quiet(const char* id) {
    Params p = presetById(id).params;
    p.set(P::heave_amp, 0.0);
    return p;
}

}  // namespace

// At the balanced state with the vessel still, every derivative is zero.
TEST(Rhs, BalancedStateIsAnEquilibrium) {
    for (const char* id : {"P0", "A1", "A4", "I1", "I2", "K0"}) {
        const Params p = quiet(id);
        const ModelConstants c = buildModelConstants(p);
        const HeaveInput h(p);
        const StateArray x = equilibriumState(c, 0.0, 0.0);
        StateArray xd{};
        ASSERT_EQ(calcRhs(c, h, 50.0, x.data(), xd.data()), 0);
        for (std::size_t i = 0; i < kStateSize; ++i) EXPECT_NEAR(xd[i], 0.0, 1e-9) << id << " x" << i + 1;
        const Signals s = calcSignals(c, x.data());
        EXPECT_NEAR(s.bitLoad, p[P::W_bit], 1e-6) << id;
    }
}

TEST(Rhs, SwitchedOffOptionsAreFrozen) {
    Params p = presetById("P0").params;
    const ModelConstants c = buildModelConstants(p);
    const HeaveInput h(p);
    StateArray x = equilibriumState(c, 0.0, 0.0);
    x[kX3Swash] = 0.1;
    x[kX6ActVel] = 0.2;
    StateArray xd{};
    ASSERT_EQ(calcRhs(c, h, 40.0, x.data(), xd.data()), 0);
    for (int i : {kX3Swash, kX4SwashRate, kX5ActPos, kX6ActVel, kX15SubPos, kX16SubVel, kZ1Pade, kZ2Pade})
        EXPECT_EQ(xd[i], 0.0) << i;
}

TEST(Rhs, ExhaustedGasVolumeIsARecoverableError) {
    const Params p = presetById("A1").params;
    const ModelConstants c = buildModelConstants(p);
    const HeaveInput h(p);
    StateArray x = equilibriumState(c, 0.0, 0.0);
    x[kX1HeavePos] = 1.1 * p[P::V0] / p[P::A1];  // retraction beyond the whole gas volume
    StateArray xd{};
    EXPECT_EQ(calcRhs(c, h, 40.0, x.data(), xd.data()), 1);
}

// The analytic Jacobian agrees with central differences of the RHS at random states in the
// sliding regime (away from the contact kink), for every option combination.
TEST(Jacobian, MatchesCentralDifferences) {
    std::mt19937_64 rng(42);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const char* id : {"P0", "A1", "I1", "L1"}) {
        for (double tau : {0.0, 0.07}) {
            Params p = presetById(id).params;
            p.set(P::tau_d, tau);
            const ModelConstants c = buildModelConstants(p);
            const HeaveInput h(p);
            for (int trial = 0; trial < 20; ++trial) {
                StateArray x = equilibriumState(c, 0.0, 0.0);
                for (std::size_t i = 0; i < kStateSize; ++i) x[i] += 0.01 * u(rng);
                // velocities well outside the friction regularisation band for some trials
                const double vs = trial % 2 ? 0.3 : 0.002;
                for (int i : {kX2HeaveVel, kX8CompVel, kX10BlockVel, kX12UpperVel, kX14LowerVel, kX16SubVel, kX6ActVel})
                    x[i] = vs * u(rng);
                x[kX13LowerPos] = c.bal.x13 - 0.005;  // keep the bit pressed in (no kink nearby)
                if (c.sub) x[kX15SubPos] = c.bal.x15 - 0.005;
                if (!c.sub) x[kX14LowerVel] = 0.001 * u(rng);
                else x[kX16SubVel] = 0.001 * u(rng);
                std::vector<double> jac(kStateSize * kStateSize);
                calcJacobian(c, x.data(), jac.data());
                for (std::size_t j = 0; j < kStateSize; ++j) {
                    const double hstep = 1e-7 * std::max(1.0, std::abs(x[j])) *
                                         ((j == kX2HeaveVel || j == kX8CompVel || j == kX10BlockVel) ? 1e-2 : 1.0);
                    StateArray xp = x, xm = x, fp{}, fm{};
                    xp[j] += hstep;
                    xm[j] -= hstep;
                    ASSERT_EQ(calcRhs(c, h, 45.0, xp.data(), fp.data()), 0);
                    ASSERT_EQ(calcRhs(c, h, 45.0, xm.data(), fm.data()), 0);
                    for (std::size_t i = 0; i < kStateSize; ++i) {
                        const double fd = (fp[i] - fm[i]) / (2 * hstep);
                        const double an = jac[j * kStateSize + i];
                        EXPECT_NEAR(an, fd, 1e-5 * std::max(1.0, std::abs(fd)))
                            << id << " tau " << tau << " d f" << i + 1 << "/d x" << j + 1;
                    }
                }
            }
        }
    }
}

namespace {

// Records the mechanical energy at every sample after the run has been disturbed.
struct EnergySink : SampleSink {
    const Simulation* sim = nullptr;
    std::vector<double> energy;
    void onSample(const Sample& s) override {
        energy.push_back(calcMechanicalEnergy(sim->constants(), s.x.data()));
    }
};

// Passive chain, vessel still, kicked by raising the formation 5 mm; returns E(t) over 20 s.
std::vector<double> kickedEnergy(Params p) {
    p.set(P::heave_amp, 0.0);
    p.set(P::active_on, 0);
    Simulation sim(p);
    EnergySink sink;
    sink.sim = &sim;
    sim.advanceTo(0.1, sink);
    Params kicked = p;
    kicked.set(P::y_ref_offset, 0.005);
    EXPECT_EQ(sim.setParams(kicked), EditEffect::kContinued);
    sink.energy.clear();
    sim.advanceTo(20.0, sink);
    return sink.energy;
}

Params conservative() {
    Params p = presetById("P0").params;
    for (P k : {P::c1, P::c2, P::c_mud, P::c6, P::F1, P::F3, P::Cf_drag}) p.set(k, 0.0);
    return p;
}

}  // namespace

// Without any dissipative term the autonomous chain conserves its mechanical energy.
TEST(Energy, ConservedWithoutDissipation) {
    const std::vector<double> e = kickedEnergy(conservative());
    const double e0 = e.front();
    double maxDev = 0;
    for (double v : e) maxDev = std::max(maxDev, std::abs(v - e0));
    // the kick stores ~0.5 * k_chain * (5 mm)^2 ~ 6 J; integration error must be far below
    EXPECT_LT(maxDev, 5e-3) << "energy drift " << maxDev << " J";
}

// Each dissipative term alone only removes energy: E(t) never rises (to integration accuracy).
TEST(Energy, NoDissipativeTermCreatesEnergy) {
    const std::vector<std::pair<P, double>> terms{
        {P::c1, 25000}, {P::c2, 30000}, {P::c_mud, 10}, {P::c6, 1e5},
        {P::F1, 15000}, {P::F3, 1000},  {P::Cf_drag, 0.01}};
    for (const auto& [key, value] : terms) {
        Params p = conservative();
        p.set(key, value);
        const std::vector<double> e = kickedEnergy(p);
        double maxRise = 0;
        for (std::size_t i = 1; i < e.size(); ++i) maxRise = std::max(maxRise, e[i] - e[i - 1]);
        EXPECT_LT(maxRise, 5e-3) << paramSpec(key).key;
        EXPECT_LT(e.back(), e.front()) << paramSpec(key).key << " dissipated nothing";
    }
}

// Reduced case with a closed form: sub and bit on k_bs + k6 above a (near) immovable lump
// oscillate at omega_bs = sqrt((k_bs + k6)/m_bs), paper eq. (10).
TEST(ReducedCase, SubAndBitRingAtTheirLocalFrequency) {
    Params p = presetById("I1").params;
    p.set(P::heave_amp, 0.0);
    p.set(P::c6, 0.0);
    p.set(P::F_bs, 0.0);
    p.set(P::m4, 1e7);
    Simulation sim(p);
    struct Bits : SampleSink {
        std::vector<std::pair<double, double>> z;
        void onSample(const Sample& s) override { z.emplace_back(s.t, s.x[kX15SubPos]); }
    } sink;
    sim.advanceTo(0.05, sink);
    Params kicked = p;
    kicked.set(P::y_ref_offset, 0.001);
    ASSERT_EQ(sim.setParams(kicked), EditEffect::kContinued);
    sink.z.clear();
    sim.advanceTo(2.0, sink);
    // new static position of the bit: k6 (y_ref' - x) = k6 (y_ref - x0) + (k6 + k_bs)(x - x0)
    const double x0 = sim.constants().bal.x15;
    const double xEq = x0 + 0.001 * 3.6e6 / (3.6e6 + 3.0e4);
    std::vector<double> upCrossings;
    for (std::size_t i = 1; i < sink.z.size(); ++i) {
        const auto [t0, a] = sink.z[i - 1];
        const auto [t1, b] = sink.z[i];
        if (a - xEq < 0 && b - xEq >= 0) upCrossings.push_back(t0 + (t1 - t0) * (xEq - a) / (b - a));
    }
    ASSERT_GE(upCrossings.size(), 10u);
    const double period = (upCrossings.back() - upCrossings.front()) / static_cast<double>(upCrossings.size() - 1);
    const double omega = 2 * std::numbers::pi / period;
    EXPECT_NEAR(omega, std::sqrt((3.0e4 + 3.6e6) / 1200.0), 0.02);  // 55.0 rad/s
}
