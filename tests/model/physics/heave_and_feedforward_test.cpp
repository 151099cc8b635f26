// Heave input (regular and JONSWAP), SplitMix64 and the feed-forward design rule, against their
// closed forms and reference values.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <cmath>

#include "model/physics/feedforward.h"
#include "model/physics/heave.h"
#include "model/io/scenario.h"

using namespace heavelab;

TEST(SplitMix64, MatchesTheReferenceCheckValues) {
    SplitMix64 g(1);
    EXPECT_DOUBLE_EQ(g.nextUniform(), 0.5665615751722809);
    EXPECT_DOUBLE_EQ(g.nextUniform(), 0.7457817572627011);
    EXPECT_DOUBLE_EQ(g.nextUniform(), 0.9710027535867962);
}

TEST(RegularHeave, MatchesTheClosedFormInsideTheRamp) {
    const HeaveInput h(presetById("A1").params);
    const HeaveSample s = h.eval(15.0);
    EXPECT_NEAR(s.z, 0.0, 1e-12);
    EXPECT_NEAR(s.zd, -0.188496, 1e-6);
    EXPECT_NEAR(s.zdd, -0.0471239, 1e-7);
}

TEST(RegularHeave, IsThePlainSineAfterTheRamp) {
    const HeaveInput h(presetById("A1").params);
    const double w = 2 * std::numbers::pi / 10;
    for (double t : {30.0, 47.3, 123.4}) {
        const HeaveSample s = h.eval(t);
        EXPECT_NEAR(s.z, 0.6 * std::sin(w * t), 1e-14);
        EXPECT_NEAR(s.zd, 0.6 * w * std::cos(w * t), 1e-14);
        EXPECT_NEAR(s.zdd, -0.6 * w * w * std::sin(w * t), 1e-14);
    }
    EXPECT_EQ(h.eval(0.0).z, 0.0);
    EXPECT_EQ(h.eval(0.0).zd, 0.0);
}

// The analytic derivatives agree with central differences of the displacement (C2 input).
TEST(RegularHeave, DerivativesAreConsistentThroughTheRamp) {
    const HeaveInput h(presetById("A1").params);
    const double e = 1e-4;
    for (double t = 0.5; t < 40; t += 1.7) {
        const HeaveSample s = h.eval(t);
        EXPECT_NEAR((h.eval(t + e).z - h.eval(t - e).z) / (2 * e), s.zd, 1e-7) << t;
        EXPECT_NEAR((h.eval(t + e).zd - h.eval(t - e).zd) / (2 * e), s.zdd, 1e-7) << t;
    }
}

TEST(JonswapHeave, AmplitudesMatchTheSpectrum) {
    Params p = presetById("J1").params;
    const auto comps = buildWaveComponents(p);
    ASSERT_EQ(comps.size(), 200u);
    double sum = 0, sq = 0;
    for (const auto& c : comps) {
        sum += c.amp;
        sq += c.amp * c.amp;
    }
    EXPECT_NEAR(sum, 4.35128, 1e-5);
    EXPECT_NEAR(std::sqrt(sq / 2), 0.29917, 1e-5);
    EXPECT_NEAR(comps[0].omega, 0.25 + 0.5 * 1.75 / 200, 1e-15);
    EXPECT_DOUBLE_EQ(comps[0].phase, 2 * std::numbers::pi * 0.5665615751722809);
}

TEST(JonswapHeave, SameSeedSameSeaDifferentSeedDifferentSea) {
    Params p = presetById("J1").params;
    const HeaveInput a(p), b(p);
    p.set(P::seed, 2);
    const HeaveInput c(p);
    EXPECT_EQ(a.eval(77.7).z, b.eval(77.7).z);
    EXPECT_NE(a.eval(77.7).z, c.eval(77.7).z);
}

// A live sea-state edit cross-fades: displacement and velocity continuous, C2 overall.
TEST(HeaveBlend, EditsKeepTheHeaveSmooth) {
    Params p = presetById("A1").params;
    HeaveInput h(p);
    const HeaveSample before = h.eval(60.0);
    p.set(P::heave_amp, 1.5);
    p.set(P::heave_T, 8.0);
    h.blendTo(p, 60.0, 8.0);
    const HeaveSample at = h.eval(60.0);
    EXPECT_DOUBLE_EQ(before.z, at.z);
    EXPECT_DOUBLE_EQ(before.zd, at.zd);
    EXPECT_DOUBLE_EQ(before.zdd, at.zdd);
    // a second edit during the first blend is also seamless
    const HeaveSample mid = h.eval(63.0);
    p.set(P::heave_amp, 0.3);
    h.blendTo(p, 63.0, 8.0);
    EXPECT_DOUBLE_EQ(mid.z, h.eval(63.0).z);
    EXPECT_DOUBLE_EQ(mid.zd, h.eval(63.0).zd);
    // after the blend it is the new sine
    const double w = 2 * std::numbers::pi / 8.0;
    EXPECT_NEAR(h.eval(80.0).z, 0.3 * std::sin(w * 80.0), 1e-14);
}

TEST(FeedForward, DesignRuleGivesTheSpecDefaults) {
    const FeedForwardGains g = designFeedForward(Params{});
    EXPECT_NEAR(g.ks2, -0.9987735797, 1e-9);
    EXPECT_NEAR(g.ks3, 0.0606288004, 1e-9);
}

TEST(FeedForward, DesignRuleWithoutDelayMatchesTheClosedForm) {
    Params p;
    p.set(P::tau_d, 0.0);
    const FeedForwardGains g = designFeedForward(p);
    EXPECT_NEAR(g.ks2, -0.9994805765, 1e-9);
    EXPECT_NEAR(g.ks3, -0.0094006106, 1e-9);
}
