// Simulation object: equilibrium, determinism, chunking, edits, failure reporting.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <cmath>
#include <string>
#include <vector>

#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {

struct Collect : SampleSink {
    std::vector<Sample> samples;
    std::vector<ContactEvent> events;
    void onSample(const Sample& s) override { samples.push_back(s); }
    void onEvent(const ContactEvent& e) override { events.push_back(e); }
};

bool sameSamples(const std::vector<Sample>& a, const std::vector<Sample>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i].t != b[i].t || a[i].x != b[i].x) return false;
    return true;
}

}  // namespace

TEST(Simulation, WithTheVesselStillTheBitLoadStaysAtW) {
    Params p = presetById("A1").params;
    p.set(P::heave_amp, 0.0);
    Simulation sim(p);
    Collect c;
    sim.advanceTo(20.0, c);
    ASSERT_EQ(c.samples.size(), 4001u);
    const ModelConstants& mc = sim.constants();
    for (const Sample& s : c.samples) {
        ASSERT_NEAR(s.s.bitLoad, 60000.0, 1e-3) << s.t;
        ASSERT_NEAR(s.x[kX13LowerPos], mc.bal.x13, 1e-10) << s.t;
        ASSERT_NEAR(s.s.ropeLoad, mc.bal.T2, 1e-3) << s.t;
    }
}

TEST(Simulation, OutputGridIsExact) {
    Simulation sim(presetById("A3").params);
    Collect c;
    sim.advanceTo(1.0, c);
    ASSERT_EQ(c.samples.size(), 201u);
    for (std::size_t k = 0; k < c.samples.size(); ++k) EXPECT_EQ(c.samples[k].t, static_cast<double>(k) * 0.005);
    EXPECT_EQ(sim.sampleIndex(), 200);
    EXPECT_DOUBLE_EQ(sim.time(), 1.0);
}

TEST(Simulation, SameParametersGiveBitIdenticalRuns) {
    const Params p = presetById("A3").params;
    Collect a, b;
    Simulation(p).advanceTo(40.0, a);
    Simulation(p).advanceTo(40.0, b);
    EXPECT_TRUE(sameSamples(a.samples, b.samples));
}

// The GUI advances in chunks; the result must not depend on where the chunks end.
TEST(Simulation, ChunkedAdvanceEqualsOneAdvance) {
    const Params p = presetById("P0").params;
    Collect whole, chunked;
    Simulation(p).advanceTo(40.0, whole);
    Simulation sim(p);
    for (double t = 0.0; t < 40.0;) {
        t = std::min(40.0, t + 0.0371);
        sim.advanceTo(t, chunked);
    }
    EXPECT_TRUE(sameSamples(whole.samples, chunked.samples));
}

TEST(Simulation, FormationEditContinuesAndChangesTheBitLoad) {
    Params p = presetById("A1").params;
    Simulation sim(p);
    Collect c;
    sim.advanceTo(50.0, c);
    const long k = sim.sampleIndex();
    p.set(P::k6, 3.6e6);
    EXPECT_EQ(sim.setParams(p), EditEffect::kContinued);
    EXPECT_EQ(sim.sampleIndex(), k);
    EXPECT_EQ(sim.setParams(p), EditEffect::kNone);
    sim.advanceTo(51.0, c);
    EXPECT_EQ(c.samples.back().t, 51.0);
    EXPECT_EQ(sim.constants().k6, 3.6e6);
    // the static bit weight is kept: y_ref re-balanced for the new stiffness
    EXPECT_NEAR(sim.constants().yRef - sim.constants().bal.bitPos, 60000.0 / 3.6e6, 1e-12);
}

TEST(Simulation, DepthEditRebalancesAndRestartsFromTheNewEquilibrium) {
    Params p = presetById("A1").params;
    Simulation sim(p);
    Collect c;
    sim.advanceTo(10.0, c);
    p.set(P::D_sea, 100);
    EXPECT_EQ(sim.setParams(p), EditEffect::kRestarted);
    EXPECT_EQ(sim.sampleIndex(), -1);
    Collect after;
    sim.advanceTo(1.0, after);
    EXPECT_EQ(after.samples.front().t, 0.0);
    EXPECT_NEAR(after.samples.front().x[kX13LowerPos], -0.630247, 1e-6);  // static balance of A4
}

TEST(Simulation, ABadEditIsRefusedAndTheRunContinuesUnchanged) {
    Params p = presetById("A1").params;
    Simulation sim(p);
    Collect c;
    sim.advanceTo(5.0, c);
    Params bad = p;
    bad.set(P::W_bit, 900000);  // BHA too light
    EXPECT_THROW(sim.setParams(bad), BalanceError);
    EXPECT_EQ(sim.params(), p);
    sim.advanceTo(6.0, c);
    EXPECT_EQ(c.samples.back().t, 6.0);
}

TEST(Simulation, ActiveEngageMidRunIsBumpless) {
    Params p = presetById("P0").params;
    Simulation sim(p);
    Collect c;
    sim.advanceTo(60.0, c);
    p.set(P::active_on, 1);
    ASSERT_EQ(sim.setParams(p), EditEffect::kContinued);
    c.samples.clear();
    sim.advanceTo(61.0, c);
    double maxForce = 0;
    for (const Sample& s : c.samples) maxForce = std::max(maxForce, std::abs(s.s.actForce));
    EXPECT_LT(std::abs(c.samples[1].s.actForce), 5e3);
    EXPECT_LT(maxForce, 50e3);
}

TEST(Simulation, HeaveEditMidRunKeepsVesselStatesOnTheHeave) {
    Params p = presetById("A1").params;
    Simulation sim(p);
    Collect c;
    sim.advanceTo(60.0, c);
    p.set(P::heave_amp, 1.0);
    ASSERT_EQ(sim.setParams(p), EditEffect::kContinued);
    sim.advanceTo(100.0, c);
    // after the cross-fade the integrated x1 equals the prescribed new sine
    const double w = 2 * std::numbers::pi / 10.0;
    EXPECT_NEAR(c.samples.back().x[kX1HeavePos], 1.0 * std::sin(w * 100.0), 1e-5);
}

// A run the solver cannot finish fails with a message saying what and when, and no crash.
// (100 000 steps of at most 1 us cannot cover a 1 s output interval: CV_TOO_MUCH_WORK.)
TEST(Simulation, SolverFailureSaysWhatAndWhen) {
    Params p = presetById("A1").params;
    p.set(P::max_step, 1e-6);
    p.set(P::dt_out, 1.0);
    Simulation sim(p);
    Collect c;
    try {
        sim.advanceTo(5.0, c);
        FAIL() << "expected a SimulationError";
    } catch (const SimulationError& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find("CV_TOO_MUCH_WORK"), std::string::npos) << msg;
        EXPECT_NE(msg.find("at t = 0.1"), std::string::npos) << msg;
        EXPECT_NEAR(e.time(), 0.1, 1e-3);
        EXPECT_TRUE(sim.failed());
        EXPECT_EQ(c.samples.size(), 1u);  // the t = 0 sample, the last good one
    }
    EXPECT_THROW(sim.advanceTo(6.0, c), SimulationError);
    sim.reset();
    EXPECT_FALSE(sim.failed());
    EXPECT_EQ(sim.sampleIndex(), -1);
}

TEST(Simulation, LiftOffAndTouchDownAreLocatedByRootFinding) {
    // a passive, literal-damping run bounces the bit (off bottom ~19 % of the time)
    Params p = presetById("P0").params;
    for (P k : {P::c1, P::c2, P::c_mud, P::c6}) p.set(k, 0.0);
    p.set(P::tau_d, 0.0);
    p.set(P::t_end, 150);
    Simulation sim(p);
    Collect c;
    sim.advanceTo(150.0, c);
    const SolverStats st = sim.stats();
    ASSERT_GT(st.liftOffs, 3);
    EXPECT_LE(std::abs(st.liftOffs - st.touchDowns), 1);
    ASSERT_EQ(c.events.size(), static_cast<std::size_t>(st.liftOffs + st.touchDowns));
    // each lift-off lies between the last on-bottom sample and the first off-bottom sample
    for (const ContactEvent& e : c.events) {
        const auto k = static_cast<std::size_t>(std::floor(e.t / 0.005));
        ASSERT_LT(k + 1, c.samples.size());
        const double before = c.samples[k].s.bitLoad;
        const double after = c.samples[k + 1].s.bitLoad;
        if (e.kind == ContactEvent::Kind::kLiftOff) {
            EXPECT_GT(before, 0.0) << e.t;
            EXPECT_EQ(after, 0.0) << e.t;
        } else {
            EXPECT_EQ(before, 0.0) << e.t;
            EXPECT_GT(after, 0.0) << e.t;
        }
    }
}

// An edit before anything was emitted is the same as starting with the new parameters.
TEST(Simulation, EditBeforeTheFirstSampleEqualsAFreshRun) {
    Params p = presetById("A1").params;
    Params q = p;
    q.set(P::heave_amp, 0.9);
    q.set(P::k6, 2e6);
    Simulation edited(p);
    EXPECT_EQ(edited.setParams(q), EditEffect::kContinued);
    Collect a, b;
    edited.advanceTo(20.0, a);
    Simulation(q).advanceTo(20.0, b);
    EXPECT_TRUE(sameSamples(a.samples, b.samples));
}
