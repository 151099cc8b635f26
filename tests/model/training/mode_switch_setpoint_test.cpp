// The driller's WOB setpoint across a switch of the compensation mode: the static balance of
// wob_setpoint.h against its linearisation and against the full model settled in still water,
// and the console's switch (stroke hold on engaging, the air taking over on going passive)
// keeping the bit load at the setpoint chosen before it, in both orders, without a jump.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "model/io/scenario.h"
#include "model/physics/model_setup.h"
#include "model/run/simulation.h"
#include "model/training/console_actions.h"
#include "model/training/faults.h"
#include "model/training/wob_setpoint.h"

using namespace heavelab;

namespace {

struct Collect : SampleSink {
    std::vector<Sample> samples;
    void onSample(const Sample& s) override { samples.push_back(s); }
};

// A3 with the vessel still and no Coulomb friction, so that "settled" has one meaning (with
// Coulomb friction a still compensator stops anywhere within its breakaway force).
Params stillFrictionless() {
    Params p = presetById("A3").params;
    p.set(P::heave_amp, 0.0);
    p.set(P::F1, 0.0);
    p.set(P::F3, 0.0);
    return p;
}

// Events built as the console builds them, each on top of the parameters the ones before set.
struct Script {
    Params now;
    std::vector<ScenarioEvent> events;
    void act(double t, ConsoleAction a) {
        ScenarioEvent e = consoleActionEvent(now, a, t);
        now = applyEvent(now, e);
        events.push_back(std::move(e));
    }
    void fault(double t, P key, double v) {
        ScenarioEvent e{t, {{key, v}}, "fault"};
        now = applyEvent(now, e);
        events.push_back(std::move(e));
    }
};

std::vector<Sample> run(const Params& start, const Script& s, double tEnd) {
    Simulation sim(start);
    sim.setEventSchedule(EventSchedule(s.events));
    Collect col;
    sim.advanceTo(tEnd, col);
    return col.samples;
}

double meanBitLoad(const std::vector<Sample>& v, double t0, double t1) {
    double sum = 0;
    int n = 0;
    for (const Sample& s : v)
        if (s.t >= t0 && s.t <= t1) {
            sum += s.s.bitLoad;
            ++n;
        }
    return sum / n;
}

double maxDeviation(const std::vector<Sample>& v, double t0, double t1, double from) {
    double d = 0;
    for (const Sample& s : v)
        if (s.t >= t0 && s.t <= t1) d = std::max(d, std::abs(s.s.bitLoad - from));
    return d;
}

}  // namespace

TEST(ModeSwitchSetpoint, StaticBalanceIsTheBalanceAtZeroTrimAndItsLinearisationNearIt) {
    for (double active : {1.0, 0.0}) {
        Params p = presetById("A3").params;
        p.set(P::active_on, active);
        const ModelConstants c = buildModelConstants(p);
        EXPECT_EQ(wobSetpoint(p, c), p[P::W_bit]);  // u = 0 is the root exactly
        EXPECT_EQ(staticCompensator(p, c).stroke, 0.0);
        // a trim of 0.1 mm: the air spring's curvature adds (kappa + 1)/2 A1 u/V0 ~ 3e-6 of it
        p.set(P::y_ref_offset, 1e-4);
        const double k = staticBitStiffness(c);
        EXPECT_NEAR(wobSetpoint(p, c) - p[P::W_bit], k * 1e-4, 5e-6 * k * 1e-4) << "active " << active;
        // the trim for a setpoint gives that setpoint back
        const double y = trimForWob(p, c, 47321.0);
        p.set(P::y_ref_offset, y);
        EXPECT_NEAR(wobSetpoint(p, c), 47321.0, 1e-6);
    }
}

TEST(ModeSwitchSetpoint, StaticBalanceIsWhereTheFullModelSettles) {
    // passive and active, with a trim, a held stroke and a set air pressure: the bit load and
    // the stroke the full model settles at in still water
    struct Case {
        double active, trim, hold, p0Factor;
    };
    for (const Case& k : {Case{0, -0.2, 0, 1}, Case{1, 0.01, 0, 1}, Case{1, -0.15, -0.18, 1},
                          Case{0, -0.05, 0, 1.004}}) {
        Params p = stillFrictionless();
        p.set(P::active_on, k.active);
        p.set(P::y_ref_offset, k.trim);
        p.set(P::stroke_hold, k.hold);
        const double p0 = buildModelConstants(p).p0 * k.p0Factor;
        if (k.p0Factor != 1) p.set(P::p0, p0);
        const ModelConstants c = buildModelConstants(p);
        const StaticCompensator st = staticCompensator(p, c);
        Simulation sim(p);
        Collect col;
        sim.advanceTo(600.0, col);
        const Sample& last = col.samples.back();
        EXPECT_NEAR(last.s.bitLoad, st.bitLoad, 2e-3 * std::abs(st.bitLoad))
            << "active " << k.active << " trim " << k.trim << " hold " << k.hold;
        EXPECT_NEAR(last.x[kX7CompPos] - last.x[kX1HeavePos], st.stroke, 1e-3);
    }
}

TEST(ModeSwitchSetpoint, PickUpWhilePassiveThenActiveOnHoldsTheChosenSetpoint) {
    const Params start = stillFrictionless();
    Script s{start, {}};
    s.fault(5.0, P::active_on, 0.0);  // the actuator trips
    s.act(10.0, {ConsoleActionKind::kSetWobSetpoint, 55000.0});
    s.act(12.0, {ConsoleActionKind::kSetWobSetpoint, 50000.0});
    s.act(250.0, {ConsoleActionKind::kSetActive, 1.0});
    ASSERT_EQ(s.events.back().set.size(), 2u);  // the stroke it engages at comes with it
    EXPECT_EQ(s.events.back().set[1].first, P::stroke_hold);
    EXPECT_NEAR(wobSetpoint(s.now, buildModelConstants(s.now)), 50000.0, 1e-6);
    const std::vector<Sample> v = run(start, s, 600.0);
    const double passive = meanBitLoad(v, 240.0, 250.0);
    EXPECT_NEAR(passive, 50000.0, 500.0);  // settled passive, before the switch
    EXPECT_LT(maxDeviation(v, 250.0, 600.0, passive), 0.01 * 50000.0);  // no jump, no drift
    EXPECT_NEAR(meanBitLoad(v, 550.0, 600.0), 50000.0, 500.0);
}

TEST(ModeSwitchSetpoint, PickUpWhileActiveThenActiveOffHoldsTheChosenSetpoint) {
    const Params start = stillFrictionless();
    Script s{start, {}};
    s.act(10.0, {ConsoleActionKind::kSetWobSetpoint, 55000.0});
    s.act(12.0, {ConsoleActionKind::kSetWobSetpoint, 50000.0});
    s.act(60.0, {ConsoleActionKind::kSetActive, 0.0});
    ASSERT_EQ(s.events.back().set.size(), 2u);  // the air pressure that takes over comes with it
    EXPECT_EQ(s.events.back().set[1].first, P::p0);
    EXPECT_NEAR(wobSetpoint(s.now, buildModelConstants(s.now)), 50000.0, 1e-6);
    const std::vector<Sample> v = run(start, s, 400.0);
    const double active = meanBitLoad(v, 50.0, 60.0);
    EXPECT_NEAR(active, 50000.0, 500.0);
    EXPECT_LT(maxDeviation(v, 60.0, 400.0, active), 0.01 * 50000.0);
    EXPECT_NEAR(meanBitLoad(v, 350.0, 400.0), 50000.0, 500.0);
}

TEST(ModeSwitchSetpoint, BackAndForthKeepsTheSetpointOnTheRockOfTheActuatorFailureExercise) {
    // EX1's string and rock (1200 m, k6 3.6e6) in still water: passive pick-ups, on, a slack-off
    // while active, off, on again; after each switch the bit load stays at the last setpoint
    Params start = stillFrictionless();
    start.set(P::D_sea, 1200.0);
    start.set(P::k6, 3.6e6);
    Script s{start, {}};
    s.fault(5.0, P::active_on, 0.0);
    s.act(10.0, {ConsoleActionKind::kSetWobSetpoint, 50000.0});
    s.act(200.0, {ConsoleActionKind::kSetActive, 1.0});
    s.act(250.0, {ConsoleActionKind::kSetWobSetpoint, 65000.0});
    s.act(300.0, {ConsoleActionKind::kSetActive, 0.0});
    s.act(500.0, {ConsoleActionKind::kSetActive, 1.0});
    const std::vector<Sample> v = run(start, s, 700.0);
    EXPECT_NEAR(meanBitLoad(v, 190.0, 200.0), 50000.0, 500.0);
    EXPECT_LT(maxDeviation(v, 200.0, 249.9, 50000.0), 500.0);  // until the slack-off
    EXPECT_NEAR(meanBitLoad(v, 290.0, 300.0), 65000.0, 650.0);
    EXPECT_LT(maxDeviation(v, 300.0, 700.0, 65000.0), 650.0);
    EXPECT_NEAR(meanBitLoad(v, 650.0, 700.0), 65000.0, 650.0);
}

TEST(ModeSwitchSetpoint, InTheActuatorFailureExercisesSeaTheActiveBitLoadReturnsToTheSetpoint) {
    // EX1 as a trainee meets it: the actuator trips at 120 s in a 0.6 m, 10 s sea on very hard
    // rock (the passive bit bounces), two pick-ups, then active compensation on: the active
    // system's mean bit load over whole waves settles at the setpoint the pick-ups chose
    Params start = presetById("A3").params;
    start.set(P::D_sea, 1200.0);
    start.set(P::k6, 3.6e6);
    start.set(P::heave_amp, 0.6);
    start.set(P::heave_T, 10.0);
    Script s{start, {}};
    s.fault(120.0, P::active_on, 0.0);
    s.act(125.0, {ConsoleActionKind::kSetWobSetpoint, 55000.0});
    s.act(127.0, {ConsoleActionKind::kSetWobSetpoint, 50000.0});
    s.act(140.0, {ConsoleActionKind::kSetActive, 1.0});
    EXPECT_NEAR(wobSetpoint(s.now, buildModelConstants(s.now)), 50000.0, 1e-6);
    const std::vector<Sample> v = run(start, s, 500.0);
    EXPECT_NEAR(meanBitLoad(v, 400.0, 500.0), 50000.0, 500.0);
    double lowest = 1e300;
    for (const Sample& x : v)
        if (x.t >= 200.0) lowest = std::min(lowest, x.s.bitLoad);
    EXPECT_GT(lowest, 0.0);  // on bottom throughout once the active system has settled
}

TEST(ModeSwitchSetpoint, ARepairOfTheActuatorEngagesItWhereTheCompensatorStands) {
    const Params start = stillFrictionless();
    Script s{start, {}};
    s.fault(5.0, P::active_on, 0.0);
    s.act(10.0, {ConsoleActionKind::kSetWobSetpoint, 50000.0});
    const ScenarioEvent repair = makeRepairEvent(FaultId::kActuatorFailure, s.now, start, 20.0);
    const Params after = applyEvent(s.now, repair);
    EXPECT_TRUE(after.flag(P::active_on));
    EXPECT_EQ(after[P::stroke_hold], staticCompensator(s.now, buildModelConstants(s.now)).stroke);
    EXPECT_NEAR(wobSetpoint(after, buildModelConstants(after)), 50000.0, 1e-6);
}

TEST(ModeSwitchSetpoint, PausedPickUpsThenActiveOnInTheExercisesSeaKeepTheBitOnBottom) {
    // as an instructor tried it: the run frozen after the failure, two pick-ups and active
    // compensation on in the same output step; passive, the pick-ups set the air pressure, so
    // nothing jumps and the active system engages near where it will hold
    Params start = presetById("A3").params;
    start.set(P::D_sea, 1200.0);
    start.set(P::k6, 3.6e6);
    Script s{start, {}};
    s.fault(120.0, P::active_on, 0.0);
    s.act(130.0, {ConsoleActionKind::kSetWobSetpoint, 55000.0});
    s.act(130.0, {ConsoleActionKind::kSetWobSetpoint, 50000.0});
    s.act(130.02, {ConsoleActionKind::kSetActive, 1.0});
    EXPECT_EQ(s.events[1].set[0].first, P::p0);  // passive: the compensator pressure
    const std::vector<Sample> v = run(start, s, 300.0);
    EXPECT_NEAR(meanBitLoad(v, 250.0, 300.0), 50000.0, 500.0);  // by the exercise's end
    double lowest = 1e300;
    for (const Sample& x : v)
        if (x.t >= 150.0) lowest = std::min(lowest, x.s.bitLoad);
    EXPECT_GT(lowest, 40000.0);  // within the scoring band from 20 s after the switch
}
