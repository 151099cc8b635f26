// Lanes on one sea (model/run/lanes.h): what a lane beside lane A starts a run from when lane A's
// timed events reach every lane — its live edits kept, lane A's sea, and the keys the events set
// back at the lane's own start values on that sea.
#include <gtest/gtest.h>

#include "model/io/scenario.h"
#include "model/run/lanes.h"

namespace heavelab {
namespace {

TEST(Lanes, RunStartBesideAKeepsTheEditsAndPutsTheEventKeysBackAtTheLanesStart) {
    const Params a = presetById("A3").params;
    Params start = presetById("I1").params;
    start.set(P::k6, 2e6);
    // events of lane A: a sea change (a shared key) and a sensor fault (a lane's own key)
    ScenarioEvent sea{100, {{P::heave_amp, 2.5}}, "sea rises", {}};
    ScenarioEvent fault{150, {{P::sensor_gain, 0.5}}, "sensor", {}};
    // the lane now: on lane A's sea, both events applied, and a live edit of k_bs
    Params live = onTheSeaOf(start, a);
    live.set(P::heave_amp, 2.5);
    live.set(P::sensor_gain, 0.5);
    live.set(P::k_bs, 12345.0);

    const Params p = runStartBesideA(live, start, a, {sea, fault});
    EXPECT_EQ(p[P::k_bs], 12345.0);                       // the edit stays
    EXPECT_EQ(p[P::k6], 2e6);                             // the lane's own parameter
    EXPECT_EQ(p[P::heave_amp], a[P::heave_amp]);          // lane A's sea, before its event
    EXPECT_EQ(p[P::sensor_gain], start[P::sensor_gain]);  // the lane's own start value
    EXPECT_EQ(p[P::t_end], a[P::t_end]);                  // lane A's run length
    EXPECT_EQ(p[P::sub_on], start[P::sub_on]);            // I1's impedance sub

    // without events and edits: the lane on lane A's sea
    EXPECT_EQ(runStartBesideA(start, start, a, {}), onTheSeaOf(start, a));
}

TEST(Lanes, RunStartBesideALeavesADerivedKeyDerived) {
    const Params a = presetById("A3").params;
    const Params start = presetById("I1").params;
    ASSERT_FALSE(start.isSet(P::k3));  // EA / D_sea unless set
    Params live = onTheSeaOf(start, a);
    live.set(P::k3, 5e6);
    const ScenarioEvent e{10, {{P::k3, 5e6}}, "", {}};
    EXPECT_FALSE(runStartBesideA(live, start, a, {e}).isSet(P::k3));
}

}  // namespace
}  // namespace heavelab
