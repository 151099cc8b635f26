// Heave-sensor faults of the feed-forward: the defaults leave the ideal sensor, gain 0 and a
// dropout remove the feed-forward, a rate bias drives the swash plate to ks2 b / ks4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {

struct Collect : SampleSink {
    std::vector<Sample> samples;
    void onSample(const Sample& s) override { samples.push_back(s); }
};

Collect run(const Params& p, const std::vector<ScenarioEvent>& events, double tEnd) {
    Simulation sim(p);
    sim.setEventSchedule(EventSchedule(events));
    Collect c;
    sim.advanceTo(tEnd, c);
    return c;
}

double bitPp(const Collect& c, double t0) {
    double lo = 1e300, hi = -1e300;
    for (const Sample& s : c.samples) {
        if (s.t < t0) continue;
        lo = std::min(lo, s.s.bitLoad);
        hi = std::max(hi, s.s.bitLoad);
    }
    return hi - lo;
}

}  // namespace

TEST(HeaveSensor, HealthyValuesGiveTheDefaultRunBitForBit) {
    const Params p = presetById("A3").params;
    Params q = p;
    q.set(P::sensor_gain, 1.0);
    q.set(P::sensor_bias, 0.0);
    q.set(P::sensor_hold, 0.0);
    const Collect a = run(p, {}, 30.0);
    const Collect b = run(q, {}, 30.0);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t i = 0; i < a.samples.size(); ++i) ASSERT_EQ(a.samples[i].x, b.samples[i].x);
}

// gain 0: the feed-forward input ks2 * 0 is the input with ks2 = 0 (same RHS and Jacobian)
TEST(HeaveSensor, GainZeroIsNoFeedForwardAndTheBitLoadVariationGrows) {
    const Params p = presetById("A1").params;
    Params dead = p;
    dead.set(P::sensor_gain, 0.0);
    Params noFf = p;
    noFf.set(P::ks2, 0.0);
    const Collect healthy = run(p, {}, 200.0);
    const Collect a = run(dead, {}, 200.0);
    const Collect b = run(noFf, {}, 200.0);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    double worst = 0;
    for (std::size_t i = 0; i < a.samples.size(); ++i)
        worst = std::max(worst, std::abs(a.samples[i].s.bitLoad - b.samples[i].s.bitLoad));
    EXPECT_LT(worst, 1e-6);  // N
    EXPECT_GT(bitPp(a, 100.0), 5.0 * bitPp(healthy, 100.0));
    RecordProperty("bit_pp_kN_healthy", std::to_string(bitPp(healthy, 100.0) / 1e3));
    RecordProperty("bit_pp_kN_gain0", std::to_string(bitPp(a, 100.0) / 1e3));
}

// A dropout at 100 s by event is, in this model, the gain-0 event: a held measurement has no
// rate and no acceleration. Before the event the run is the healthy one.
TEST(HeaveSensor, DropoutByEventHoldsTheMeasurement) {
    const Params p = presetById("A1").params;
    const Collect hold = run(p, {{100.0, {{P::sensor_hold, 1.0}}, "MRU dropout"}}, 160.0);
    const Collect zero = run(p, {{100.0, {{P::sensor_gain, 0.0}}, ""}}, 160.0);
    const Collect healthy = run(p, {}, 160.0);
    ASSERT_EQ(hold.samples.size(), zero.samples.size());
    for (std::size_t i = 0; i < hold.samples.size(); ++i) {
        ASSERT_EQ(hold.samples[i].x, zero.samples[i].x);
        if (hold.samples[i].t < 100.0 - 0.05) {
            ASSERT_EQ(hold.samples[i].x, healthy.samples[i].x);
        }
    }
    EXPECT_GT(bitPp(hold, 120.0), 5.0 * bitPp(healthy, 120.0));
}

// Vessel still, rate bias b: the swash loop x3'' ms = ks1 (ks2 b - ks4 x3) - frs x3' settles at
// x3 = ks2 b / ks4 (independent of the mechanics, which do not feed back into it).
TEST(HeaveSensor, RateBiasDrivesTheSwashPlateToKs2BOverKs4) {
    Params p = presetById("A1").params;
    p.set(P::heave_amp, 0.0);
    const double b = 1e-3;
    p.set(P::sensor_bias, b);
    Simulation sim(p);
    Collect c;
    sim.advanceTo(600.0, c);
    const double expect = p[P::ks2] * b / p[P::ks4];  // about -0.06 m
    EXPECT_NEAR(c.samples.back().x[kX3Swash], expect, 0.01 * std::abs(expect));
    // the vessel does not heave: the fault alone moves the actuator
    EXPECT_EQ(c.samples.back().x[kX1HeavePos], 0.0);
}

TEST(HeaveSensor, SensorKeysAreRangeChecked) {
    Params p;
    EXPECT_THROW(p.set(P::sensor_gain, -0.1), std::invalid_argument);
    EXPECT_THROW(p.set(P::sensor_gain, 2.5), std::invalid_argument);
    EXPECT_THROW(p.set(P::sensor_bias, 1.0), std::invalid_argument);
    EXPECT_EQ(p[P::sensor_gain], 1.0);
    EXPECT_EQ(p[P::sensor_bias], 0.0);
    EXPECT_FALSE(p.flag(P::sensor_hold));
}
