// Scoring: each rule on constructed signals with a known answer, the 0-100 formula,
// reactions (in time, late, never, wrong action, fault that never came), the setpoint following
// events, and the scenario "scoring" section (round trip, errors naming the key, v1 unchanged).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "model/physics/model_setup.h"
#include "model/io/scenario.h"
#include "model/training/scoring.h"
#include "model/training/wob_setpoint.h"

using namespace heavelab;

namespace {

constexpr double kDt = 0.01;

Params base() {
    return presetById("A3").params;
}

RuleConfig rule(RuleKind k, double weight, double limit) {
    RuleConfig r;
    r.kind = k;
    r.weight = weight;
    r.limit = limit;
    return r;
}

ScoringConfig only(RuleConfig r) {
    ScoringConfig c;
    c.rules = {r};
    return c;
}

// n samples at kDt with a healthy state (bit at W, stroke 0, rope at its static load)
std::vector<Sample> healthy(int n) {
    const ModelConstants c = buildModelConstants(base());
    std::vector<Sample> v(static_cast<std::size_t>(n));
    for (int k = 0; k < n; ++k) {
        v[static_cast<std::size_t>(k)].t = k * kDt;
        v[static_cast<std::size_t>(k)].s.bitLoad = 60000;
        v[static_cast<std::size_t>(k)].s.ropeLoad = c.bal.T2;
    }
    return v;
}

ScoreReport feed(Scorer& s, const std::vector<Sample>& v) {
    for (const Sample& x : v) s.onSample(x);
    return s.report();
}

std::string errorOf(const std::string& json) {
    try {
        parseScenario(json, "ex.json");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(accepted)";
}

std::string withScoring(const std::string& scoring) {
    return R"({"schema_version": 2, "model": {"D_sea": 1200, "k6": 3.6e6}, "t_end": 300,
              "events": [{"t": 100, "set": {"active_on": false}, "label": "actuator failure"}],
              "scoring": )" +
           scoring + "}";
}

}  // namespace

TEST(Scoring, WobBandIsTheFractionOfTimeWithinTheBand) {
    std::vector<Sample> v = healthy(1000);
    for (int k = 600; k < 1000; ++k) v[static_cast<std::size_t>(k)].s.bitLoad = 60000 + 15000;
    v[100].s.bitLoad = 60000 - 10000;  // on the band edge: inside
    Scorer s(only(rule(RuleKind::kWobBand, 40, 10000)), base());
    const ScoreReport r = feed(s, v);
    // each sample counts the interval since the one before; the first counts 0:
    // in band: samples 1..599 (599 dt) of 999 dt
    ASSERT_EQ(r.rules.size(), 1u);
    EXPECT_EQ(r.rules[0].name, "wob_band");
    EXPECT_NEAR(r.rules[0].value, 599.0 / 999.0, 1e-12);
    EXPECT_NEAR(r.rules[0].points, 40 * 599.0 / 999.0, 1e-9);
    EXPECT_EQ(r.rules[0].maxPoints, 40);
    EXPECT_NEAR(r.score, 100 * 599.0 / 999.0, 1e-9);
}

TEST(Scoring, LiftOffsAndTimeOffBottom) {
    std::vector<Sample> v = healthy(1000);
    // three dips to 0: 10, 20 and 20 samples off bottom = 0.5 s; a negative value counts as off too
    for (int k = 100; k < 110; ++k) v[static_cast<std::size_t>(k)].s.bitLoad = 0;
    for (int k = 300; k < 320; ++k) v[static_cast<std::size_t>(k)].s.bitLoad = 0;
    for (int k = 500; k < 520; ++k) v[static_cast<std::size_t>(k)].s.bitLoad = k == 510 ? -1 : 0;
    ScoringConfig c;
    c.rules = {rule(RuleKind::kLiftOffs, 15, 10), rule(RuleKind::kOffBottom, 15, 5)};
    Scorer s(c, base());
    const ScoreReport r = feed(s, v);
    EXPECT_EQ(r.rules[0].value, 3);
    EXPECT_NEAR(r.rules[0].points, 15 * (1 - 3.0 / 10), 1e-12);
    EXPECT_NEAR(r.rules[1].value, 0.5, 1e-9);
    EXPECT_EQ(r.rules[1].unit, "s");
    EXPECT_NEAR(r.rules[1].points, 15 * (1 - 0.5 / 5), 1e-9);
    EXPECT_NEAR(r.score, 100 * (10.5 + 13.5) / 30, 1e-9);
}

TEST(Scoring, StrokeHitsAndRopePeaksCountExcursions) {
    std::vector<Sample> v = healthy(1000);
    const Params p = base();
    const double half = 0.5 * p[P::stroke_max];
    const double t2 = buildModelConstants(p).bal.T2;
    // two stroke excursions beyond 0.9 x half-stroke (one of them positive, one negative, each
    // several samples long), one grazing 0.89 (not a hit)
    for (int k = 100; k < 130; ++k) v[static_cast<std::size_t>(k)].s.stroke = 0.95 * half;
    for (int k = 400; k < 410; ++k) v[static_cast<std::size_t>(k)].s.stroke = -0.9 * half;
    v[600].s.stroke = 0.89 * half;
    // four rope peaks above 1.1 x T2 (the default threshold), limit 3: no points left
    for (int k : {200, 250, 700, 900}) v[static_cast<std::size_t>(k)].s.ropeLoad = 1.2 * t2;
    ScoringConfig c;
    c.rules = {rule(RuleKind::kStrokeHits, 10, 5), rule(RuleKind::kRopePeaks, 10, 3)};
    Scorer s(c, p);
    ScoreReport r = feed(s, v);
    EXPECT_EQ(r.rules[0].value, 2);
    EXPECT_NEAR(r.rules[0].points, 10 * (1 - 2.0 / 5), 1e-12);
    EXPECT_EQ(r.rules[1].value, 4);
    EXPECT_EQ(r.rules[1].points, 0);
    // an absolute threshold above the peaks: none
    c.rules[1].threshold = 1.3 * t2;
    Scorer s2(c, p);
    r = feed(s2, v);
    EXPECT_EQ(r.rules[1].value, 0);
    EXPECT_EQ(r.rules[1].points, 10);
}

TEST(Scoring, FromExcludesTheStart) {
    std::vector<Sample> v = healthy(1000);                                       // 0 .. 9.99 s
    for (int k = 0; k < 200; ++k) v[static_cast<std::size_t>(k)].s.bitLoad = 0;  // before 2 s
    ScoringConfig c;
    c.fromS = 2.0;
    c.rules = {rule(RuleKind::kWobBand, 1, 10000), rule(RuleKind::kOffBottom, 1, 1),
               rule(RuleKind::kLiftOffs, 1, 1)};
    Scorer s(c, base());
    const ScoreReport r = feed(s, v);
    EXPECT_NEAR(r.rules[0].value, 1.0, 0);  // samples 200..999, all at W
    EXPECT_EQ(r.rules[1].value, 0);
    EXPECT_EQ(r.rules[2].value, 0);
    EXPECT_EQ(r.score, 100);
}

TEST(Scoring, ReactionTimesInTimeLateNeverWrongAndVoid) {
    const Params p = base();
    const ScenarioEvent fault{10.0, {{P::active_on, 0.0}}, "actuator failure"};
    ExpectedReaction er;
    er.fault = std::string("actuator failure");
    er.action = {P::active_on, ActionCondition::Op::kEquals, 1.0};
    er.withinS = 30;
    er.weight = 20;
    ScoringConfig c;
    c.rules = {};
    c.reactions = {er};
    auto scoreWith = [&](std::vector<std::pair<ScenarioEvent, double>> evs) {
        Scorer s(c, p, {fault});
        for (auto& [e, t] : evs) s.onEvent(e, t);
        return s.report().rules.at(0);
    };
    const ScenarioEvent on{0, {{P::active_on, 1.0}}, "", EventSource::kTrainee};
    const ScenarioEvent wrong{0, {{P::active_on, 0.0}}, "", EventSource::kTrainee};
    RuleScore r = scoreWith({{fault, 10.0}, {on, 25.0}});
    EXPECT_EQ(r.name, "reaction: actuator failure");
    EXPECT_EQ(r.value, 15.0);
    EXPECT_EQ(r.points, 20.0);
    r = scoreWith({{fault, 10.0}, {on, 55.0}});  // 45 s: 15 s late of 30 -> half
    EXPECT_EQ(r.value, 45.0);
    EXPECT_NEAR(r.points, 10.0, 1e-12);
    r = scoreWith({{fault, 10.0}, {on, 75.0}});  // 65 s > 2 x 30
    EXPECT_EQ(r.points, 0.0);
    r = scoreWith({{fault, 10.0}});
    EXPECT_TRUE(std::isnan(r.value));
    EXPECT_EQ(r.points, 0.0);
    EXPECT_EQ(r.maxPoints, 20.0);
    r = scoreWith({{fault, 10.0}, {wrong, 12.0}});
    EXPECT_EQ(r.points, 0.0);
    // an instructor event doing the right thing is not the trainee's reaction
    ScenarioEvent byInstructor = on;
    byInstructor.by = EventSource::kInstructor;
    r = scoreWith({{fault, 10.0}, {byInstructor, 12.0}});
    EXPECT_EQ(r.points, 0.0);
    // an action before the fault does not answer it
    r = scoreWith({{on, 5.0}, {fault, 10.0}});
    EXPECT_EQ(r.points, 0.0);
    // the fault never came: void (not counted)
    r = scoreWith({{on, 25.0}});
    EXPECT_EQ(r.maxPoints, 0.0);
    Scorer none(c, p, {fault});
    EXPECT_EQ(none.report().score, 100.0);
    // by index: the first event of the list
    c.reactions[0].fault = std::size_t{0};
    r = scoreWith({{fault, 10.0}, {on, 20.0}});
    EXPECT_EQ(r.name, "reaction: event 0");
    EXPECT_EQ(r.value, 10.0);
    c.reactions[0].fault = std::size_t{3};
    EXPECT_THROW(Scorer(c, p, {fault}), std::invalid_argument);
}

TEST(Scoring, ActionConditions) {
    ActionCondition any{P::y_ref_offset, ActionCondition::Op::kAnyChange, 0};
    EXPECT_TRUE(any.matches(P::y_ref_offset, -0.3));
    EXPECT_FALSE(any.matches(P::k6, 1));
    ActionCondition atMost{P::y_ref_offset, ActionCondition::Op::kAtMost, 0.01};
    EXPECT_TRUE(atMost.matches(P::y_ref_offset, 0.01));
    EXPECT_FALSE(atMost.matches(P::y_ref_offset, 0.02));
    ActionCondition atLeast{P::F1, ActionCondition::Op::kAtLeast, 5};
    EXPECT_TRUE(atLeast.matches(P::F1, 5));
    EXPECT_FALSE(atLeast.matches(P::F1, 4.9));
}

TEST(Scoring, SetpointFollowsSlackOffUnlessTheExerciseFixesIt) {
    const Params p = base();
    const ModelConstants c = buildModelConstants(p);
    const double trim = trimForWob(p, c, 80000);
    std::vector<Sample> v = healthy(200);
    for (int k = 100; k < 200; ++k) v[static_cast<std::size_t>(k)].s.bitLoad = 80000;
    const ScenarioEvent slack{1.0, {{P::y_ref_offset, trim}}, "slack off", EventSource::kTrainee};
    ScoringConfig follow = only(rule(RuleKind::kWobBand, 1, 5000));
    Scorer s(follow, p);
    for (const Sample& x : v) {
        if (x.t == 1.0) s.onEvent(slack, 1.0);
        s.onSample(x);
    }
    EXPECT_NEAR(s.report().rules[0].value, 1.0, 1e-12);
    ScoringConfig fixed = follow;
    fixed.wobSetpoint = 60000;
    Scorer f(fixed, p);
    for (const Sample& x : v) {
        if (x.t == 1.0) f.onEvent(slack, 1.0);
        f.onSample(x);
    }
    EXPECT_NEAR(f.report().rules[0].value, 99.0 / 199.0, 1e-12);  // samples 1..99 of 199 dt
}

TEST(Scoring, JsonReport) {
    ScoreReport r;
    r.score = 72.5;
    r.rules = {{"wob_band", 0.5, "-", 20, 40}, {"reaction: x", NAN, "s", 0, 20}};
    EXPECT_EQ(scoreReportToJson(r),
              "{\n  \"score\": 72.5,\n  \"rules\": [\n    {\n      \"name\": \"wob_band\",\n"
              "      \"value\": 0.5,\n      \"unit\": \"-\",\n      \"points\": 20.0,\n"
              "      \"max_points\": 40.0\n    },\n    {\n      \"name\": \"reaction: x\",\n"
              "      \"value\": null,\n      \"unit\": \"s\",\n      \"points\": 0.0,\n"
              "      \"max_points\": 20.0\n    }\n  ]\n}\n");
}

TEST(ScoringSection, ParsesRoundTripsAndKeepsV1Unchanged) {
    const Scenario sc = parseScenario(withScoring(R"({"from_s": 30, "wob_setpoint_N": 60000,
        "rules": {"wob_band": {"weight": 40, "limit": 8000}, "stroke_hits": {"fraction": 0.8},
                  "rope_peaks": {"threshold_N": 1.4e6}},
        "reactions": [{"fault": "actuator failure", "action": {"key": "active_on", "equals": true},
                       "within_s": 20, "weight": 25},
                      {"fault": 0, "action": {"key": "y_ref_offset"}}]})"));
    ASSERT_TRUE(sc.scoring.has_value());
    const ScoringConfig& c = *sc.scoring;
    EXPECT_EQ(c.fromS, 30);
    EXPECT_EQ(c.wobSetpoint, 60000);
    ASSERT_EQ(c.rules.size(), 3u);
    EXPECT_EQ(c.rules[0].kind, RuleKind::kWobBand);
    EXPECT_EQ(c.rules[0].limit, 8000);
    EXPECT_EQ(c.rules[1].fraction, 0.8);
    EXPECT_EQ(c.rules[1].weight, 15);  // default kept
    EXPECT_EQ(c.rules[2].threshold, 1.4e6);
    ASSERT_EQ(c.reactions.size(), 2u);
    EXPECT_EQ(std::get<std::string>(c.reactions[0].fault), "actuator failure");
    EXPECT_EQ(c.reactions[0].action.op, ActionCondition::Op::kEquals);
    EXPECT_EQ(c.reactions[0].action.value, 1.0);
    EXPECT_EQ(c.reactions[0].withinS, 20);
    EXPECT_EQ(std::get<std::size_t>(c.reactions[1].fault), 0u);
    EXPECT_EQ(c.reactions[1].action.op, ActionCondition::Op::kAnyChange);
    const Scenario back = parseScenario(scenarioToJson(sc));
    EXPECT_EQ(back.scoring, sc.scoring);
    EXPECT_EQ(back.events, sc.events);
    // trainee events round-trip
    Scenario t = sc;
    t.events.push_back({120, {{P::active_on, 1.0}}, "restart", EventSource::kTrainee});
    const Scenario tb = parseScenario(scenarioToJson(t));
    EXPECT_EQ(tb.events, t.events);
    EXPECT_NE(scenarioToJson(t).find("\"by\": \"trainee\""), std::string::npos);
    // every v1 preset: no scoring, saved as v1 byte for byte
    for (const Scenario& p : presets()) {
        EXPECT_FALSE(p.scoring.has_value());
        EXPECT_NE(scenarioToJson(p).find("\"schema_version\": 1"), std::string::npos);
        EXPECT_EQ(scenarioToJson(p).find("scoring"), std::string::npos);
    }
}

TEST(ScoringSection, RulesInOneOrderHoweverTheFileListsThem) {
    // alphabetical, as a sorting JSON writer (the session file's header) gives them back
    const Scenario sc = parseScenario(withScoring(R"({"rules": {"liftoffs": {}, "off_bottom": {}, "rope_peaks": {},
        "stroke_hits": {}, "wob_band": {}}})"));
    ASSERT_TRUE(sc.scoring.has_value());
    std::vector<RuleKind> kinds;
    for (const RuleConfig& r : sc.scoring->rules) kinds.push_back(r.kind);
    EXPECT_EQ(kinds, (std::vector<RuleKind>{RuleKind::kWobBand, RuleKind::kLiftOffs, RuleKind::kOffBottom,
                                            RuleKind::kStrokeHits, RuleKind::kRopePeaks}));
}

TEST(ScoringSection, ErrorsNameTheKey) {
    struct Case {
        const char* scoring;
        const char* expect;
    };
    for (
        const Case& k : std::vector<Case>{
            {R"({"weights": 1})", "unknown key \"scoring.weights\""},
            {R"({"rules": {"wob": {}}})", "unknown scoring rule \"scoring.rules.wob\""},
            {R"({"rules": {"wob_band": {"weight": -1}}})",
             "\"scoring.rules.wob_band.weight\" = -1"},
            {R"({"rules": {"liftoffs": {"limit": 0}}})", "\"scoring.rules.liftoffs.limit\" = 0"},
            {R"({"rules": {"liftoffs": {"fraction": 0.5}}})",
             "unknown key \"scoring.rules.liftoffs.fraction\""},
            {R"({"rules": {"stroke_hits": {"fraction": 1.5}}})",
             "\"scoring.rules.stroke_hits.fraction\""},
            {R"({"from_s": "x"})", "\"scoring.from_s\" has type string"},
            {R"({"reactions": [{"action": {"key": "active_on"}}]})",
             "\"scoring.reactions[0]\" has no \"fault\""},
            {R"({"reactions": [{"fault": "a"}]})", "\"scoring.reactions[0]\" has no \"action\""},
            {R"({"reactions": [{"fault": "a", "action": {"key": "active_on"}, "when": 1}]})",
             "unknown key \"scoring.reactions[0].when\""},
            {R"({"reactions": [{"fault": "a", "action": {"key": "nope"}}]})",
             "\"scoring.reactions[0].action.key\" = \"nope\""},
            {R"({"reactions": [{"fault": "a", "action": {"key": "dt_out"}}]})",
             "not a model or heave parameter"},
            {R"({"reactions": [{"fault": "a", "action": {"key": "active_on", "equals": 1, "at_most": 0}}]})",
             "at most one of"},
            {R"({"reactions": [{"fault": "a", "action": {"key": "k6", "equals": -5}}]})", "k6"},
            {R"({"reactions": [{"fault": -1, "action": {"key": "k6"}}]})",
             "\"scoring.reactions[0].fault\" must be"},
            {R"({"reactions": [{"fault": "a", "action": {"key": "k6"}, "within_s": 0}]})",
             "\"scoring.reactions[0].within_s\" = 0"},
            {R"([])", "\"scoring\" must be an object"},
        }) {
        const std::string msg = errorOf(withScoring(k.scoring));
        EXPECT_NE(msg.find(k.expect), std::string::npos) << k.scoring << " -> " << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    EXPECT_NE(errorOf(R"({"schema_version": 1, "scoring": {}})")
                  .find("\"scoring\" needs schema_version 2"),
              std::string::npos);
    EXPECT_NE(
        errorOf(R"({"schema_version": 2, "events": [{"t": 1, "set": {"F1": 1}, "by": "driller"}]})")
            .find("\"events[0].by\" is \"driller\""),
        std::string::npos);
}
