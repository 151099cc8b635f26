// Air-bank isolation mid-run (a continued change of V0): closing the valve traps the gas at its present pressure, so the
// air force is continuous across the event at any stroke, the stiffer spring holds on through
// later edits, and an explicit p0 or a restart ends the trapped state.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/io/scenario.h"
#include "model/physics/dynamics.h"
#include "model/run/continued_edit.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {

struct Last : SampleSink {
    Sample last;
    void onSample(const Sample& s) override { last = s; }
};

// A passive rig in a still sea, drill line trimmed by `trim` (m): the compensator settles off
// mid-stroke by about the trim.
Params trimmedRig(double trim) {
    Params p;
    p.set(P::active_on, 0.0);
    p.set(P::heave_amp, 0.0);
    p.set(P::y_ref_offset, trim);
    return p;
}

Sample sampleAt(const Params& p, const std::vector<ScenarioEvent>& events, double t) {
    Simulation sim(p);
    sim.setEventSchedule(EventSchedule(events));
    Last s;
    sim.advanceTo(t, s);
    return s.last;
}

double stroke(const Sample& s) { return s.x[kX1HeavePos] - s.x[kX7CompPos]; }

}  // namespace

TEST(AirBankIsolation, TrappedPressureKeepsTheAirForceOfTheStrokeByHand) {
    ModelConstants from = buildModelConstants(presetById("A3").params);
    ModelConstants to = from;
    to.V0 = 0.2 * from.V0;
    StateArray x{};
    for (double s : {-1.5, -0.6, 0.0, 0.6, 1.5}) {
        x[kX1HeavePos] = s;
        x[kX7CompPos] = 0.0;
        const double force = from.p0 * from.A1 * std::pow(1.0 - from.A1 * s / from.V0, -from.kappa);
        setGasPressure(to, trappedGasPressure(from, to, x));
        EXPECT_NEAR(to.p0 * to.A1 * std::pow(1.0 - to.A1 * s / to.V0, -to.kappa), force, 1e-9 * force) << s;
        EXPECT_DOUBLE_EQ(to.bal.kAir, to.kappa * to.p0 * to.A1 * to.A1 / to.V0);
    }
    x[kX1HeavePos] = 1.01 * to.V0 / to.A1;  // no gas left in the cylinders at this stroke
    EXPECT_THROW((void)trappedGasPressure(from, to, x), std::invalid_argument);
}

TEST(AirBankIsolation, AirForceIsContinuousAcrossTheEventAtSeveralStrokes) {
    double smallest = 1e9, largest = -1e9;
    for (double trim : {-0.8, -0.4, 0.0, 0.4, 0.8}) {
        const Params p = trimmedRig(trim);
        const double te = 40.0;
        const Sample before = sampleAt(p, {}, te);  // the same state: the event applies at te
        const Sample after = sampleAt(p, {{te, {{P::V0, 0.2 * p[P::V0]}}, "air-bank isolation"}}, te);
        ASSERT_EQ(after.t, te);
        ASSERT_NEAR(stroke(after), stroke(before), 1e-9);
        smallest = std::min(smallest, stroke(after));
        largest = std::max(largest, stroke(after));
        EXPECT_NEAR(after.s.airForce, before.s.airForce, 1e-3 * before.s.airForce)
            << "stroke " << stroke(after) << " m";
    }
    EXPECT_LT(smallest, -0.5);  // the events met the compensator well off mid-stroke both ways
    EXPECT_GT(largest, 0.5);
}

TEST(AirBankIsolation, TheTrappedGasHoldsThroughLaterEditsUntilP0IsSetOrTheRunRestarts) {
    const Params p = trimmedRig(0.6);
    Simulation sim(p);
    Last s;
    sim.advanceTo(40.0, s);
    Params isolated = p;
    isolated.set(P::V0, 0.2 * p[P::V0]);
    const double balancedP0 = sim.constants().p0;
    ASSERT_EQ(sim.setParams(isolated), EditEffect::kContinued);
    const double trapped = sim.constants().p0;
    EXPECT_GT(std::abs(trapped / balancedP0 - 1.0), 0.01);  // off mid-stroke: re-referenced
    sim.advanceTo(50.0, s);
    Params worn = isolated;
    worn.set(P::F1, 2.0 * p[P::F1]);  // another continued edit: the gas stays trapped
    ASSERT_EQ(sim.setParams(worn), EditEffect::kContinued);
    EXPECT_EQ(sim.constants().p0, trapped);
    Params setP0 = worn;
    setP0.set(P::p0, 2.0e6);  // the user's pressure wins
    ASSERT_EQ(sim.setParams(setP0), EditEffect::kContinued);
    EXPECT_EQ(sim.constants().p0, 2.0e6);
    sim.setParams(worn);
    sim.reset(isolated);  // a fresh run balances again
    EXPECT_EQ(sim.constants().p0, buildModelConstants(isolated).p0);
}
