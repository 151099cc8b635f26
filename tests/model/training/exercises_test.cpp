// The shipped exercises: they load (compiled in, listed with id/title/description), and the
// score ranks the runs as an instructor would: the model answer (right reaction) above the
// unanswered exercise, the unanswered fault below the same exercise without the fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "model/io/scenario.h"
#include "model/training/scoring.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {
ScoreReport scoreOf(const Scenario& sc) {
    return scoreRun(sc.params, sc.events, sc.scoring.value_or(ScoringConfig{}));
}
std::size_t countTrainee(const Scenario& sc) {
    return static_cast<std::size_t>(
        std::count_if(sc.events.begin(), sc.events.end(),
                      [](const ScenarioEvent& e) { return e.by == EventSource::kTrainee; }));
}
}  // namespace

TEST(Exercises, ThreeCompiledInWithMenuTextEventsAndScoring) {
    const auto all = exercises();
    ASSERT_EQ(all.size(), 3u);
    EXPECT_EQ(all[0].id, "EX1");
    EXPECT_EQ(all[1].id, "EX2");
    EXPECT_EQ(all[2].id, "EX3");
    for (const Scenario& sc : all) {
        SCOPED_TRACE(sc.id);
        EXPECT_FALSE(sc.title.empty());
        EXPECT_FALSE(sc.description.empty());
        EXPECT_FALSE(sc.events.empty());
        ASSERT_TRUE(sc.scoring.has_value());
        EXPECT_FALSE(sc.scoring->reactions.empty());
        EXPECT_EQ(countTrainee(sc), 0u);
        EXPECT_EQ(&exerciseById(sc.id), &sc);
        const Scenario& ans = exerciseAnswerById(sc.id);
        EXPECT_EQ(countTrainee(ans), 1u);
        EXPECT_EQ(ans.params, sc.params);
        EXPECT_EQ(ans.scoring, sc.scoring);
        EXPECT_EQ(ans.events.size(), sc.events.size() + 1);
        // saved and re-read: the same exercise
        const Scenario back = parseScenario(scenarioToJson(sc));
        EXPECT_EQ(back.events, sc.events);
        EXPECT_EQ(back.scoring, sc.scoring);
    }
    EXPECT_THROW((void)exerciseById("EX9"), std::invalid_argument);
}

TEST(Exercises, ModelAnswerScoresHigherThanNoReactionAndTheFaultCosts) {
    for (const Scenario& sc : exercises()) {
        SCOPED_TRACE(sc.id);
        const ScoreReport without = scoreOf(sc);
        const ScoreReport with = scoreOf(exerciseAnswerById(sc.id));
        // the reaction rule is the last one: earned with the answer, 0 without
        EXPECT_EQ(without.rules.back().points, 0.0);
        EXPECT_GT(with.rules.back().points, 0.0);
        EXPECT_GT(with.score, without.score + 10.0);
        // the physics alone (reaction rule left out) also favours the answer
        double physWith = 0, physWithout = 0;
        for (std::size_t i = 0; i + 1 < with.rules.size(); ++i) {
            physWith += with.rules[i].points;
            physWithout += without.rules[i].points;
        }
        EXPECT_GT(physWith, physWithout);
        // the same exercise without its faults (reaction void): better than the fault unanswered
        Scenario calm = sc;
        calm.events.clear();
        const ScoreReport none = scoreOf(calm);
        EXPECT_EQ(none.rules.back().maxPoints, 0.0);
        EXPECT_GT(none.score, without.score);
        std::printf("%s: no fault %.2f, fault unanswered %.2f, answered %.2f\n", sc.id.c_str(),
                    none.score, without.score, with.score);
    }
}

TEST(Exercises, BacktrackWithASnapshotAndACopiedScorerGivesTheSameScore) {
    const Scenario& sc = exerciseAnswerById("EX1");
    struct Sink : SampleSink {
        Scorer* s;
        void onSample(const Sample& x) override { s->onSample(x); }
        void onScheduledEvent(const ScenarioEvent& e, double t) override { s->onEvent(e, t); }
    } sink;
    Scorer scorer(*sc.scoring, sc.params, sc.events);
    sink.s = &scorer;
    Simulation sim(sc.params);
    sim.setEventSchedule(EventSchedule(sc.events));
    sim.advanceTo(100.0, sink);
    const SimulationSnapshot snap = sim.snapshot();
    const Scorer saved = scorer;
    sim.advanceTo(200.0, sink);
    const ScoreReport first = scorer.report();
    scorer = saved;
    sim.restore(snap);
    sim.advanceTo(200.0, sink);
    const ScoreReport again = scorer.report();
    EXPECT_EQ(first.score, again.score);
    ASSERT_EQ(first.rules.size(), again.rules.size());
    for (std::size_t i = 0; i < first.rules.size(); ++i) {
        EXPECT_EQ(first.rules[i].points, again.rules[i].points);
        EXPECT_EQ(first.rules[i].value, again.rules[i].value) << first.rules[i].name;
    }
    EXPECT_EQ(first.rules.back().value, 10.0);  // restarted at 130 s, 10 s after the failure
}
