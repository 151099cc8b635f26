// Simulation snapshots: restoring a snapshot continues exactly as the original does,
// bit for bit, in the same Simulation and in a fresh one, with events still pending, contact
// events, a sea cross-fade in progress, and before the first sample.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "model/run/events.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {

struct Collect : SampleSink {
    std::vector<Sample> samples;
    std::vector<ContactEvent> contacts;
    std::vector<std::pair<ScenarioEvent, double>> applied;
    void onSample(const Sample& s) override { samples.push_back(s); }
    void onEvent(const ContactEvent& e) override { contacts.push_back(e); }
    void onScheduledEvent(const ScenarioEvent& e, double t) override { applied.emplace_back(e, t); }
};

// Bitwise: the same doubles, not merely close ones.
bool sameBits(const Sample& a, const Sample& b) {
    return std::memcmp(&a.t, &b.t, sizeof a.t) == 0 &&
           std::memcmp(a.x.data(), b.x.data(), sizeof(double) * a.x.size()) == 0 &&
           std::memcmp(&a.s, &b.s, sizeof a.s) == 0;
}

void expectIdentical(const Collect& a, const Collect& b) {
    ASSERT_EQ(a.samples.size(), b.samples.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.samples.size(); ++i)
        if (!sameBits(a.samples[i], b.samples[i])) ++differ;
    EXPECT_EQ(differ, 0u) << "of " << a.samples.size() << " samples";
    ASSERT_EQ(a.contacts.size(), b.contacts.size());
    for (std::size_t i = 0; i < a.contacts.size(); ++i) {
        EXPECT_EQ(a.contacts[i].t, b.contacts[i].t);
        EXPECT_EQ(a.contacts[i].kind, b.contacts[i].kind);
    }
    ASSERT_EQ(a.applied.size(), b.applied.size());
    for (std::size_t i = 0; i < a.applied.size(); ++i) {
        EXPECT_EQ(a.applied[i].first, b.applied[i].first);
        EXPECT_EQ(a.applied[i].second, b.applied[i].second);
    }
}

struct Discard : SampleSink {
    void onSample(const Sample&) override {}
};

// run to t1, snapshot, run to t2 (recorded); restore in the same object and in a fresh one,
// run to t2 again: all three continuations must be bit-identical
void checkSnapshot(const Params& p, const std::vector<ScenarioEvent>& events, double t1, double t2,
                   std::size_t* contactsAfter = nullptr, std::size_t* eventsAfter = nullptr) {
    Simulation sim(p);
    sim.setEventSchedule(EventSchedule(events));
    Discard d;
    sim.advanceTo(t1, d);
    const SimulationSnapshot snap = sim.snapshot();
    Collect original;
    sim.advanceTo(t2, original);
    ASSERT_GT(original.samples.size(), 0u);

    sim.restore(snap);
    EXPECT_EQ(sim.time(), snap.t);
    EXPECT_EQ(sim.sampleIndex(), snap.k);
    Collect again;
    sim.advanceTo(t2, again);
    expectIdentical(original, again);

    Params other = presetById("A1").params;  // a fresh object built with something else
    Simulation fresh(other);
    fresh.restore(snap);
    Collect restored;
    fresh.advanceTo(t2, restored);
    expectIdentical(original, restored);
    EXPECT_EQ(fresh.params(), sim.params());
    if (contactsAfter != nullptr) *contactsAfter = original.contacts.size();
    if (eventsAfter != nullptr) *eventsAfter = original.applied.size();
}

}  // namespace

TEST(Snapshot, RestoreContinuesBitIdenticallyA3) {
    checkSnapshot(presetById("A3").params, {}, 60.0, 75.0);
}

TEST(Snapshot, RestoreWithEventsPendingAppliesThemAtTheSameTimes) {
    const Params p = presetById("A3").params;
    const std::vector<ScenarioEvent> events{
        {40.0, {{P::F1, 30000.0}}, "seal wear"},
        {62.5025, {{P::active_on, 0.0}}, "actuator failure"},
        {66.0, {{P::heave_amp, 1.2}}, "sea state rising"},  // cross-fade runs past t2
        {70.0, {{P::active_on, 1.0}}, "restart", EventSource::kTrainee},
    };
    std::size_t applied = 0;
    checkSnapshot(p, events, 60.0, 72.0, nullptr, &applied);
    EXPECT_EQ(applied, 3u);  // the event at 40 s was past when the snapshot was taken
}

TEST(Snapshot, RestoreInsideACrossFadeAndThroughContactEvents) {
    // P0 passive on very hard rock with a big sea bounces the bit: lift-offs and touch-downs
    // (root re-inits) both before and after the snapshot, and a sea cross-fade under way
    Params p = presetById("P0").params;
    p.set(P::k6, 3.6e6);
    const std::vector<ScenarioEvent> events{{35.0, {{P::heave_amp, 2.0}}, "sea state rising"}};
    std::size_t contacts = 0;
    checkSnapshot(p, events, 40.0, 70.0, &contacts);
    EXPECT_GT(contacts, 0u) << "the case is meant to have contact events after the snapshot";
}

TEST(Snapshot, BeforeTheFirstSampleIsTheStartOfTheRun) {
    const Params p = presetById("A1").params;
    const std::vector<ScenarioEvent> events{{0.0, {{P::F1, 20000.0}}, ""}};
    Simulation sim(p);
    sim.setEventSchedule(EventSchedule(events));
    const SimulationSnapshot snap = sim.snapshot();
    EXPECT_EQ(snap.k, -1);
    Collect a;
    sim.advanceTo(5.0, a);
    Simulation fresh(presetById("A3").params);
    fresh.restore(snap);
    Collect b;
    fresh.advanceTo(5.0, b);
    expectIdentical(a, b);
    EXPECT_EQ(b.applied.size(), 1u);
    // and it is the unsnapshotted run too (no re-init is made before the first sample)
    Simulation plain(p);
    plain.setEventSchedule(EventSchedule(events));
    Collect c;
    plain.advanceTo(5.0, c);
    expectIdentical(a, c);
}

TEST(Snapshot, SnapshotIsARestartLikeAContinuedEdit) {
    // Taking a snapshot re-initialises CVODE: the continuation is a valid solution of the same
    // ODE (it agrees with the unsnapshotted run to the solver tolerance), just not bit-identical.
    const Params p = presetById("A3").params;
    Simulation a(p), b(p);
    Discard d;
    a.advanceTo(60.0, d);
    b.advanceTo(60.0, d);
    (void)a.snapshot();
    Collect ca, cb;
    a.advanceTo(70.0, ca);
    b.advanceTo(70.0, cb);
    ASSERT_EQ(ca.samples.size(), cb.samples.size());
    double worst = 0;
    for (std::size_t i = 0; i < ca.samples.size(); ++i)
        worst = std::max(worst, std::abs(ca.samples[i].s.bitLoad - cb.samples[i].s.bitLoad));
    EXPECT_LT(worst, 5.0);  // N, of a 60 kN bit load (rtol 1e-8 on states of O(1 m))
}

TEST(Snapshot, FailedRunCannotBeSnapshotted) {
    Params p = presetById("A1").params;
    Simulation sim(p);
    // a schedule that fails at its event: the balance moves
    ScenarioEvent bad{1.0, {{P::D_sea, 300.0}}, ""};
    sim.setEventSchedule(EventSchedule({bad}));
    Discard d;
    EXPECT_THROW(sim.advanceTo(2.0, d), SimulationError);
    EXPECT_THROW((void)sim.snapshot(), SimulationError);
}

TEST(Snapshot, RestoreUndoesEveryModeChangeARestartAndAFailure) {
    // The snapshot is the whole run state: after the run it was taken from has changed every
    // mode (active system, delay line, sea type, feed-forward design, tolerances), restarted
    // from a balance-moving edit and failed, a restore continues bit for bit as the original
    // did, with the same contact flag, event cursor and event and contact counters.
    Params p = presetById("P0").params;
    p.set(P::k6, 3.6e6);
    const std::vector<ScenarioEvent> events{{35.0, {{P::heave_amp, 2.0}}, "sea state rising"},
                                            {55.0, {{P::F1, 30000.0}}, "seal wear"}};
    Simulation sim(p);
    sim.setEventSchedule(EventSchedule(events));
    Discard d;
    sim.advanceTo(40.0, d);
    const Params atSnapshot = sim.params();  // p with the sea of the event at 35 s
    const SimulationSnapshot snap = sim.snapshot();
    Collect original;
    sim.advanceTo(70.0, original);
    const SolverStats statsOriginal = sim.stats();
    const bool contactOriginal = sim.inContact();
    ASSERT_GT(original.contacts.size(), 0u);
    ASSERT_EQ(original.applied.size(), 1u);  // the event at 55 s

    Params q = sim.params();
    q.set(P::active_on, 1.0);
    q.set(P::tau_d, 0.1);
    q.setFromString("heave_type", "jonswap");
    q.setFromString("ff_design", "spectrum");
    q.set(P::rtol, 1e-6);
    ASSERT_EQ(sim.setParams(q), EditEffect::kContinued);
    sim.advanceTo(80.0, d);
    q.set(P::sub_on, 1.0);
    ASSERT_EQ(sim.setParams(q), EditEffect::kRestarted);
    sim.advanceTo(5.0, d);
    sim.setEventSchedule(EventSchedule({{6.0, {{P::D_sea, 300.0}}, ""}}));  // moves the balance
    EXPECT_THROW(sim.advanceTo(7.0, d), SimulationError);
    ASSERT_TRUE(sim.failed());

    sim.restore(snap);
    EXPECT_FALSE(sim.failed());
    EXPECT_EQ(sim.time(), 40.0);
    EXPECT_EQ(sim.params(), atSnapshot);
    EXPECT_EQ(sim.eventSchedule().appliedCount(), 1u);  // the event at 35 s
    Collect again;
    sim.advanceTo(70.0, again);
    expectIdentical(original, again);
    const SolverStats s = sim.stats();
    EXPECT_EQ(s.roots, statsOriginal.roots);
    EXPECT_EQ(s.liftOffs, statsOriginal.liftOffs);
    EXPECT_EQ(s.touchDowns, statsOriginal.touchDowns);
    EXPECT_EQ(s.reinits, statsOriginal.reinits);
    EXPECT_EQ(sim.inContact(), contactOriginal);
}
