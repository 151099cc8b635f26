// Console actions as trainee events: each action's keys and values against the hand-written
// rule (the drill-line trim from the static stiffness chain, the feed-forward design's default
// gains), labels, pending actions building on each other, and the no-re-balance rule.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "model/physics/model_setup.h"
#include "model/physics/params.h"
#include "model/training/console_actions.h"

using namespace heavelab;

namespace {

// 1/k_static = 1/(k_h + k_air) + 1/k2 + 1/k3 + 1/k4 + 1/k6 (active compensation, no sub)
double activeStaticStiffness(const ModelConstants& c) {
    return 1.0 / (1.0 / (c.kh + c.bal.kAir) + 1.0 / c.k2 + 1.0 / c.depth.k3 + 1.0 / c.depth.k4 + 1.0 / c.k6);
}

}  // namespace

TEST(ConsoleActions, WobSetpointTrimsTheDrillLineByTheLoadChangeOverTheStaticStiffness) {
    const Params p;  // active, no sub, W_bit = 60 kN, y_ref_offset = 0
    const ModelConstants c = buildModelConstants(p);
    ASSERT_TRUE(c.active);
    ASSERT_FALSE(c.sub);
    const ScenarioEvent e = consoleActionEvent(p, {ConsoleActionKind::kSetWobSetpoint, 81234.0}, 12.5);
    EXPECT_EQ(e.t, 12.5);
    EXPECT_EQ(e.by, EventSource::kTrainee);
    ASSERT_EQ(e.set.size(), 1u);
    EXPECT_EQ(e.set[0].first, P::y_ref_offset);
    // linearised: the air spring's curvature is of second order in the stroke (wob_setpoint.h)
    EXPECT_NEAR(e.set[0].second, (81234.0 - 60000.0) / activeStaticStiffness(c), 1e-6 * e.set[0].second);
    EXPECT_EQ(e.label, "trainee: WOB setpoint 81.2 kN");  // kN, one decimal
}

TEST(ConsoleActions, WobSetpointWithPassiveCompensationSetsTheAirPressure) {
    // passive: the drill line stays, the string's load changes by -10 kN, so it stretches less by
    // 10 kN / k_c and the compensator stands that much higher; the air carries the hook load + 10 kN
    Params p;
    p.set(P::active_on, 0.0);
    const ModelConstants c = buildModelConstants(p);
    const double kc = 1.0 / (1.0 / c.k2 + 1.0 / c.depth.k3 + 1.0 / c.depth.k4 + 1.0 / c.k6);
    const double u = 10000.0 / kc;
    const double p0 = (c.bal.airForce0 + 10000.0) / (c.A1 * std::pow(1.0 + c.A1 * u / c.V0, -c.kappa));
    const ScenarioEvent e = consoleActionEvent(p, {ConsoleActionKind::kSetWobSetpoint, 50000.0}, 1.0);
    ASSERT_EQ(e.set.size(), 1u);
    EXPECT_EQ(e.set[0].first, P::p0);
    EXPECT_NEAR(e.set[0].second, p0, 1e-9 * p0);
    EXPECT_GT(e.set[0].second, c.p0);  // less weight on the bit: more on the air
    EXPECT_EQ(e.label, "trainee: WOB setpoint 50 kN");
}

TEST(ConsoleActions, ActiveSwitchSetsTheFlag) {
    const Params p;
    const ScenarioEvent off = consoleActionEvent(p, {ConsoleActionKind::kSetActive, 0.0}, 3.0);
    ASSERT_EQ(off.set.size(), 1u);
    EXPECT_EQ(off.set[0], (std::pair<P, double>{P::active_on, 0.0}));
    EXPECT_EQ(off.label, "trainee: active compensation off");
    const ScenarioEvent on = consoleActionEvent(p, {ConsoleActionKind::kSetActive, 1.0}, 3.0);
    EXPECT_EQ(on.set[0], (std::pair<P, double>{P::active_on, 1.0}));
    EXPECT_EQ(on.label, "trainee: active compensation on");
}

TEST(ConsoleActions, RetuneSetsTheDesignRuleGainsForThePresentDelay) {
    // the design rule at the default delay and sea gives the defaults (ks2, ks3 of the model's
    // parameter table); without the delay the gains of the undelayed design
    const ScenarioEvent e = consoleActionEvent(Params{}, {ConsoleActionKind::kRetune, 0.0}, 2.0);
    ASSERT_EQ(e.set.size(), 2u);
    EXPECT_EQ(e.set[0].first, P::ks2);
    EXPECT_NEAR(e.set[0].second, -0.9987735797, 1e-9);
    EXPECT_EQ(e.set[1].first, P::ks3);
    EXPECT_NEAR(e.set[1].second, 0.0606288004, 1e-9);
    EXPECT_EQ(e.label, "trainee: retune feed-forward");
    Params noDelay;
    noDelay.set(P::tau_d, 0.0);
    const ScenarioEvent u = consoleActionEvent(noDelay, {ConsoleActionKind::kRetune, 0.0}, 2.0);
    EXPECT_NEAR(u.set[0].second, -0.9994805765, 1e-9);
    EXPECT_NEAR(u.set[1].second, -0.0094006106, 1e-9);
}

TEST(ConsoleActions, PendingActionsLaterThanNowApplyInOrder) {
    const std::vector<ScenarioEvent> pending{{1.0, {{P::active_on, 0.0}}, "a", EventSource::kTrainee},
                                             {3.0, {{P::y_ref_offset, 0.02}}, "b", EventSource::kTrainee},
                                             {3.0, {{P::y_ref_offset, 0.03}}, "c", EventSource::kTrainee}};
    const Params atTwo = pendingParams(Params{}, pending, 2.0);
    EXPECT_EQ(atTwo[P::active_on], 1.0);       // t = 1 is past: the params in force hold it already
    EXPECT_EQ(atTwo[P::y_ref_offset], 0.03);   // both later ones, in order
    const Params atHalf = pendingParams(Params{}, pending, 0.5);
    EXPECT_EQ(atHalf[P::active_on], 0.0);
    EXPECT_EQ(atHalf[P::y_ref_offset], 0.03);
    EXPECT_EQ(pendingParams(Params{}, pending, 3.0), Params{});
}

TEST(ConsoleActions, AnEventThatWouldReBalanceIsRefusedAContinuingOneAccepted) {
    const Params p;
    EXPECT_NO_THROW(requireContinuesRun(p, consoleActionEvent(p, {ConsoleActionKind::kSetWobSetpoint, 70000.0}, 1.0)));
    EXPECT_NO_THROW(requireContinuesRun(p, consoleActionEvent(p, {ConsoleActionKind::kSetActive, 0.0}, 1.0)));
    const ScenarioEvent rebalance{1.0, {{P::W_bit, 70000.0}}, "W_bit", EventSource::kTrainee};
    try {
        requireContinuesRun(p, rebalance);
        FAIL() << "a W_bit change re-balances the string";
    } catch (const std::invalid_argument& ex) {
        EXPECT_EQ(std::string(ex.what()), "it would move the static balance");
    }
    // a trim beyond the parameter's range (|y_ref_offset| <= 1 m) is refused by the range check
    EXPECT_THROW(requireContinuesRun(p, consoleActionEvent(p, {ConsoleActionKind::kSetWobSetpoint, 5e7}, 1.0)),
                 std::invalid_argument);
}
