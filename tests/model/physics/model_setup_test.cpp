// Depth-dependent quantities (their reference table) and closed-form static balancing (the
// balance table of the presets).
#include <gtest/gtest.h>

#include <string>

#include "model/physics/model_setup.h"
#include "model/io/scenario.h"

using namespace heavelab;

namespace {
Params preset(const char* id) { return presetById(id).params; }
}  // namespace

TEST(DepthQuantities, MatchTheReferenceTableAt1200m) {
    const DepthQuantities d = calcDepthQuantities(preset("A1"));
    EXPECT_NEAR(d.k3, 2.275e6, 1.0);
    EXPECT_NEAR(d.k4, 1.82e6, 1.0);
    EXPECT_NEAR(d.m3, 43200, 0.01);
    EXPECT_NEAR(d.m4, 77690, 0.01);
    EXPECT_NEAR(d.m5, 16498.5, 0.1);
    EXPECT_NEAR(d.m6, 19505.5, 0.1);
    EXPECT_NEAR(d.F4, 4619.6, 0.1);
    EXPECT_NEAR(d.F5, 5930.9, 0.1);
    EXPECT_NEAR(d.c3, 12000, 1e-9);
    EXPECT_NEAR(d.c4, 15000, 1e-9);
    EXPECT_NEAR(d.lenDp, 1270, 1e-9);
    EXPECT_NEAR(d.rhoMud, 1750.55, 1e-9);
}

TEST(DepthQuantities, MatchTheReferenceTableAt100m) {
    const DepthQuantities d = calcDepthQuantities(preset("A4"));
    EXPECT_NEAR(d.k3, 2.73e7, 1.0);
    EXPECT_NEAR(d.m3, 3600, 0.01);
    EXPECT_NEAR(d.m5, 1374.9, 0.1);
    EXPECT_NEAR(d.F4, 385.0, 0.1);
    EXPECT_NEAR(d.c3, 1000, 1e-9);
}

TEST(DepthQuantities, OverridesReplaceFormulas) {
    Params p = preset("A1");
    p.set(P::k3, 2.3e6);
    p.set(P::m6, 0.0);
    const DepthQuantities d = calcDepthQuantities(p);
    EXPECT_DOUBLE_EQ(d.k3, 2.3e6);
    EXPECT_DOUBLE_EQ(d.m6, 0.0);
    EXPECT_NEAR(d.k4, 1.82e6, 1.0);
}

TEST(DepthQuantities, BhaIsTruncatedInAShortHole) {
    Params p;
    p.set(P::D_drill, 300);
    p.set(P::L_dc, 250);
    const DepthQuantities d = calcDepthQuantities(p);
    EXPECT_DOUBLE_EQ(d.lenDc, 250);
    EXPECT_DOUBLE_EQ(d.lenHw, 50);
    EXPECT_DOUBLE_EQ(d.lenDp, 0);
}

struct BalanceRow {
    const char* id;
    double p0MPa, air, t2, t3, t4, x9, x11, x13, x15, yRef, kAir;
};

class BalanceTable : public ::testing::TestWithParam<BalanceRow> {};

TEST_P(BalanceTable, MatchesTheReferenceBalance) {
    const BalanceRow r = GetParam();
    const ModelConstants c = buildModelConstants(preset(r.id));
    const Balance& b = c.bal;
    EXPECT_NEAR(b.p0 * 1e-6, r.p0MPa, 1e-6);
    EXPECT_NEAR(b.airForce0 * 1e-3, r.air, 1e-3);
    EXPECT_NEAR(b.T2 * 1e-3, r.t2, 1e-3);
    EXPECT_NEAR(b.T3 * 1e-3, r.t3, 1e-3);
    EXPECT_NEAR(b.T4 * 1e-3, r.t4, 1e-3);
    EXPECT_NEAR(b.x9, r.x9, 1e-6);
    EXPECT_NEAR(b.x11, r.x11, 1e-6);
    EXPECT_NEAR(b.x13, r.x13, 1e-6);
    if (c.sub) {
        EXPECT_NEAR(b.x15, r.x15, 1e-6);
    }
    EXPECT_NEAR(b.yRef, r.yRef, 1e-6);
    EXPECT_NEAR(b.kAir * 1e-3, r.kAir, 1e-3);
}

// The reference balance (I1/I2 at 3600 kN/m; A1/A4 at 1200 kN/m).
INSTANTIATE_TEST_SUITE_P(
    Presets, BalanceTable,
    ::testing::Values(
        BalanceRow{"A1", 4.835866, 1499.118, 1253.868, 861.468, 532.182, -0.417956, -0.796623, -1.089031, 0, -1.039031, 49.447},
        BalanceRow{"A4", 3.862169, 1197.272, 952.022, 559.622, 532.182, -0.317341, -0.337840, -0.630247, 0, -0.580247, 39.491},
        BalanceRow{"I1", 4.865371, 1508.265, 1263.015, 870.615, 541.329, -0.421005, -0.803693, -1.101126, 0.093979, 0.110645, 49.749},
        BalanceRow{"I2", 3.891675, 1206.419, 961.169, 568.769, 541.329, -0.320390, -0.341224, -0.638657, 0.556448, 0.573115, 39.793}),
    [](const auto& row) { return std::string(row.param.id); });

TEST(Balance, OtherFormationsOnlyMoveYRefByWOverK6) {
    const ModelConstants a1 = buildModelConstants(preset("A1"));
    const ModelConstants a3 = buildModelConstants(preset("A3"));
    EXPECT_DOUBLE_EQ(a1.bal.x13, a3.bal.x13);
    EXPECT_NEAR(a3.bal.yRef - a1.bal.yRef, 60000.0 / 3.6e6 - 60000.0 / 1.2e6, 1e-12);
}

TEST(Balance, SubSitsAboveMidStroke) {
    const ModelConstants c = buildModelConstants(preset("I1"));
    EXPECT_NEAR(c.bal.x15 - c.bal.x13, 1.195, 5e-4);
}

TEST(Balance, BhaTooLightForTheBitWeightIsRefusedWithTheNumbers) {
    Params p = preset("A1");
    p.set(P::W_bit, 600000);
    try {
        buildModelConstants(p);
        FAIL() << "expected BalanceError";
    } catch (const BalanceError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("W_bit"), std::string::npos) << msg;
        EXPECT_NE(msg.find("600 kN"), std::string::npos) << msg;
        EXPECT_NE(msg.find("T4"), std::string::npos) << msg;
    }
}

TEST(Balance, LinearSealGivesTheSpecEquivalentDamping) {
    const ModelConstants c = buildModelConstants(preset("L1"));
    EXPECT_DOUBLE_EQ(c.F1, 0.0);
    EXPECT_NEAR(c.c1, 75660.6, 0.1);  // preset L1
}
