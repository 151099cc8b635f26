// Events added while running (Simulation::addEvent: a trainee's console action): added
// at or after nextQuietEventTime(), the run is bit for bit the run that had the event in its
// schedule from t = 0 -- so a live session re-runs exactly from its file, and the live score
// equals `heavelab-cli run --score` with the actions written as events.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <vector>

#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {

struct Collect : SampleSink {
    std::vector<Sample> samples;
    std::vector<double> applied;
    void onSample(const Sample& s) override { samples.push_back(s); }
    void onScheduledEvent(const ScenarioEvent&, double t) override { applied.push_back(t); }
};

bool sameBits(const Sample& a, const Sample& b) {
    return std::memcmp(&a.t, &b.t, sizeof a.t) == 0 && std::memcmp(a.x.data(), b.x.data(), sizeof(double) * a.x.size()) == 0 &&
           std::memcmp(&a.s, &b.s, sizeof a.s) == 0;
}

}  // namespace

TEST(QuietEvents, AnEventAddedMidRunGivesTheRunThatKnewItFromTheStart) {
    const Params p = presetById("A3").params;
    // live: a scenario event at 20 s known up front, then two actions decided at 31.3 s and 47 s
    const ScenarioEvent fault{20.0, {{P::sensor_gain, 0.8}}, "gain error"};
    Simulation live(p);
    live.setEventSchedule(EventSchedule({fault}));
    Collect lc;
    live.advanceTo(31.3, lc);
    const double ta = live.nextQuietEventTime();
    const double dt = p[P::dt_out];
    EXPECT_GT(ta, live.time());
    EXPECT_LE(ta, live.time() + p[P::max_step] + dt + 1e-12);  // at most one step and a sample later
    EXPECT_THROW(live.addEvent({live.time(), {{P::active_on, 0.0}}, "too early"}), std::invalid_argument);
    const ScenarioEvent off{ta, {{P::active_on, 0.0}}, "trainee: compensation off"};
    live.addEvent(off);
    live.advanceTo(47.0, lc);
    const ScenarioEvent on{live.nextQuietEventTime(), {{P::active_on, 1.0}}, "trainee: compensation on"};
    live.addEvent(on);
    live.advanceTo(60.0, lc);

    Simulation file(p);
    file.setEventSchedule(EventSchedule({fault, off, on}));
    Collect fc;
    file.advanceTo(60.0, fc);

    ASSERT_EQ(lc.samples.size(), fc.samples.size());
    ASSERT_EQ(lc.samples.size(), 12001u);
    std::size_t differing = 0;
    for (std::size_t i = 0; i < lc.samples.size(); ++i) differing += sameBits(lc.samples[i], fc.samples[i]) ? 0 : 1;
    EXPECT_EQ(differing, 0u);
    EXPECT_EQ(lc.applied, (std::vector<double>{20.0, off.t, on.t}));
    EXPECT_EQ(fc.applied, lc.applied);
    // and the actions did something: compensation off for 16 s changes the actuator force to zero
    const auto k = static_cast<std::size_t>(std::llround(40.0 / dt));
    EXPECT_EQ(lc.samples[k].s.actForce, 0.0);
    EXPECT_NE(lc.samples[static_cast<std::size_t>(std::llround(30.0 / dt))].s.actForce, 0.0);
}

TEST(QuietEvents, BeforeTheFirstSampleAnyTimeIsQuiet) {
    Simulation sim(presetById("A3").params);
    EXPECT_EQ(sim.nextQuietEventTime(), 0.0);
}
