// Plausibility warnings on hand-built signals.
#include <gtest/gtest.h>

#include "model/analysis/plausibility.h"
#include "model/io/scenario.h"

using namespace heavelab;

TEST(Plausibility, BalancedStateIsPlausible) {
    const ModelConstants c = buildModelConstants(presetById("A1").params);
    Signals s;
    s.bitLoad = 60e3;
    s.hookLoad = c.bal.T3;
    s.lowerTension = c.bal.T4;
    EXPECT_EQ(checkPlausibility(c, s), 0u);
    EXPECT_TRUE(describePlausibility(0).empty());
}

TEST(Plausibility, EachConditionRaisesItsFlag) {
    const ModelConstants c = buildModelConstants(presetById("A1").params);
    Signals s;
    s.bitLoad = 0.0;
    s.stroke = -3.9;  // beyond 7.6/2
    s.hookLoad = 1e5;
    s.lowerTension = -1.0;
    const unsigned f = checkPlausibility(c, s);
    EXPECT_TRUE(f & kStrokeLimit);
    EXPECT_TRUE(f & kOffBottom);
    EXPECT_TRUE(f & kStringCompression);
    EXPECT_FALSE(f & kOverCapacity);  // 1.50 MN < 4.41 MN
    EXPECT_EQ(describePlausibility(f).size(), 3u);
    Params heavy = presetById("A1").params;
    heavy.set(P::capacity, 1e6);
    EXPECT_TRUE(checkPlausibility(buildModelConstants(heavy), s) & kOverCapacity);
}
