// Timed events: parsing and refusal, round trip, and the run: untouched before the
// event, the new parameters from the event on, the same rules as a live edit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "model/run/events.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {

struct Collect : SampleSink {
    std::vector<Sample> samples;
    std::vector<std::pair<ScenarioEvent, double>> applied;
    void onSample(const Sample& s) override { samples.push_back(s); }
    void onScheduledEvent(const ScenarioEvent& e, double t) override { applied.emplace_back(e, t); }
};

Collect run(const Params& p, const std::vector<ScenarioEvent>& events, double tEnd) {
    Simulation sim(p);
    sim.setEventSchedule(EventSchedule(events));
    Collect c;
    sim.advanceTo(tEnd, c);
    return c;
}

std::string v2(const std::string& events) {
    return R"({"schema_version": 2, "model": {"D_sea": 1200}, "t_end": 300, "events": )" + events + "}";
}

std::string errorOf(const std::string& json) {
    try {
        parseScenario(json, "ex.json");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(accepted)";
}

}  // namespace

// (a) + (b): A3, the actuator fails at t = 150.0025 s, between two output samples.
TEST(Events, ActuatorFailureLeavesTheRunBeforeUntouchedAndZeroesTheForceAfter) {
    const Params p = presetById("A3").params;
    const double te = 150.0025;
    const ScenarioEvent fail{te, {{P::active_on, 0.0}}, "actuator failure"};
    const Collect ref = run(p, {}, 160.0);
    const Collect ev = run(p, {fail}, 160.0);
    ASSERT_EQ(ref.samples.size(), ev.samples.size());
    ASSERT_EQ(ev.applied.size(), 1u);
    EXPECT_EQ(ev.applied[0].second, te);
    EXPECT_EQ(ev.applied[0].first.label, "actuator failure");
    const double maxStep = p[P::max_step];
    std::size_t identicalBefore = 0, before = 0;
    for (std::size_t i = 0; i < ref.samples.size(); ++i) {
        const Sample& a = ref.samples[i];
        const Sample& b = ev.samples[i];
        ASSERT_EQ(a.t, b.t);  // the output grid stays k * dt_out
        if (a.t < te) {
            ++before;
            if (a.x == b.x) ++identicalBefore;
            if (a.t < te - maxStep) {
                ASSERT_EQ(a.x, b.x) << "t = " << a.t;  // bit for bit
            }
        } else {
            ASSERT_EQ(b.s.actForce, 0.0) << "t = " << b.t;
        }
    }
    // only the samples inside the one CVODE step that was shortened to end at te may differ
    EXPECT_GE(identicalBefore, before - static_cast<std::size_t>(maxStep / p[P::dt_out]));
    RecordProperty("identical_before", static_cast<int>(identicalBefore));
    RecordProperty("samples_before", static_cast<int>(before));
    // the actuator was working before: the force is far from zero just before the failure
    double maxBefore = 0;
    for (const Sample& s : ev.samples)
        if (s.t > te - 10 && s.t < te) maxBefore = std::max(maxBefore, std::abs(s.s.actForce));
    EXPECT_GT(maxBefore, 1e4);
    // without the actuator the bit load varies much more (the passive compensator of P0)
    auto pp = [](const Collect& c, double t0) {
        double lo = 1e300, hi = -1e300;
        for (const Sample& s : c.samples)
            if (s.t >= t0) {
                lo = std::min(lo, s.s.bitLoad);
                hi = std::max(hi, s.s.bitLoad);
            }
        return hi - lo;
    };
    EXPECT_GT(pp(ev, 151.0), 3.0 * pp(ref, 151.0));
}

// The same rules as a live edit: an event on the grid point t = 100 s gives the trajectory of
// advanceTo(100) + setParams + advanceTo. Not bit for bit: with the stop time CVODE's last step
// ends on t = 100 instead of interpolating to it, a difference at the tolerance level.
TEST(Events, AnEventIsTheLiveEditAtItsTime) {
    const Params p = presetById("A1").params;
    Params edited = p;
    edited.set(P::ks3, p[P::ks3] * 1.2);
    const ScenarioEvent e{100.0, {{P::ks3, edited[P::ks3]}}, ""};
    const Collect ev = run(p, {e}, 130.0);
    Simulation sim(p);
    Collect live;
    sim.advanceTo(100.0, live);
    EXPECT_EQ(sim.setParams(edited), EditEffect::kContinued);
    sim.advanceTo(130.0, live);
    ASSERT_EQ(ev.samples.size(), live.samples.size());
    double worst = 0;
    for (std::size_t i = 0; i < ev.samples.size(); ++i)
        worst = std::max(worst, std::abs(ev.samples[i].s.bitLoad - live.samples[i].s.bitLoad));
    EXPECT_LT(worst, 1.0);  // N, against a bit-load p-p of ~4 kN
    RecordProperty("worst_bit_load_difference_N", std::to_string(worst));
}

TEST(Events, WithoutEventsTheRunIsThatOfVersionOne) {
    const Params p = presetById("A3").params;
    const Collect a = run(p, {}, 20.0);
    Simulation sim(p);
    Collect b;
    sim.advanceTo(20.0, b);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t i = 0; i < a.samples.size(); ++i) ASSERT_EQ(a.samples[i].x, b.samples[i].x);
}

TEST(Events, EventsAtZeroAndTwoAtOneTimeApplyInOrder) {
    const Params p = presetById("A1").params;
    const Collect c = run(p,
                          {{0.0, {{P::active_on, 0.0}}, "off"},
                           {50.0, {{P::active_on, 1.0}}, "on"},
                           {50.0, {{P::active_on, 0.0}}, "off again"}},
                          60.0);
    ASSERT_EQ(c.applied.size(), 3u);
    EXPECT_EQ(c.applied[2].first.label, "off again");
    for (const Sample& s : c.samples) ASSERT_EQ(s.s.actForce, 0.0) << s.t;
}

TEST(Events, ResetAndRestartingEditsRewindTheSchedule) {
    const Params p = presetById("A1").params;
    Simulation sim(p);
    sim.setEventSchedule(EventSchedule({{5.0, {{P::active_on, 0.0}}, ""}}));
    Collect c;
    sim.advanceTo(10.0, c);
    EXPECT_EQ(sim.eventSchedule().appliedCount(), 1u);
    EXPECT_FALSE(sim.params().flag(P::active_on));
    sim.reset(p);
    EXPECT_EQ(sim.eventSchedule().appliedCount(), 0u);
    sim.advanceTo(10.0, c);
    EXPECT_EQ(sim.eventSchedule().appliedCount(), 1u);
}

// (c) every shipped preset is a version-1 file and saves as version 1, text unchanged
TEST(EventsJson, VersionOneFilesStayVersionOne) {
    for (const Scenario& s : presets()) {
        EXPECT_TRUE(s.events.empty());
        const std::string text = scenarioToJson(s);
        EXPECT_NE(text.find("\"schema_version\": 1"), std::string::npos);
        EXPECT_EQ(text.find("events"), std::string::npos);
    }
}

// (e) round trip: parsed, saved as version 2, parsed again: equal, and the same text
TEST(EventsJson, EventsRoundTrip) {
    const Scenario sc = parseScenario(v2(R"([
        {"t": 100, "set": {"ks3": 0.08, "heave_type": "jonswap"}, "label": "sea change"},
        {"t": 150.5, "set": {"active_on": false}, "label": "actuator failure"},
        {"t": 200, "set": {"active_on": true}}])"),
                                      "x");
    ASSERT_EQ(sc.events.size(), 3u);
    EXPECT_EQ(sc.events[0].set[0], (std::pair<P, double>{P::ks3, 0.08}));
    EXPECT_EQ(sc.events[0].set[1], (std::pair<P, double>{P::heave_type, 1.0}));
    EXPECT_EQ(sc.events[1].t, 150.5);
    EXPECT_EQ(sc.events[1].label, "actuator failure");
    EXPECT_TRUE(sc.events[2].label.empty());
    const std::string text = scenarioToJson(sc);
    EXPECT_NE(text.find("\"schema_version\": 2"), std::string::npos);
    EXPECT_NE(text.find("\"heave_type\": \"jonswap\""), std::string::npos);
    EXPECT_NE(text.find("\"active_on\": false"), std::string::npos);
    const Scenario back = parseScenario(text, "saved");
    EXPECT_EQ(back.events, sc.events);
    EXPECT_EQ(back.params, sc.params);
    EXPECT_EQ(scenarioToJson(back), text);
}

// (d) one-line refusals naming the event and the key
TEST(EventsJson, BadEventsAreRefusedWithOneLine) {
    struct Case {
        std::string events, expect;
    };
    const std::vector<Case> cases = {
        {R"([{"t": 10, "set": {"active_on": false}, "when": 3}])", "unknown key \"events[0].when\""},
        {R"([{"t": 10, "set": {"kx": 1}}])", "unknown parameter \"events[0].set.kx\""},
        {R"([{"t": 10, "set": {"k6": -1}}])", "events[0].set.k6"},
        {R"([{"t": 10, "set": {"k6": -1}}])", "outside the allowed range"},
        {R"([{"t": 10, "set": {"active_on": "no"}}])", "expected true/false"},
        {R"([{"t": 400, "set": {"active_on": false}}])", "event 1 (t = 400 s): t is outside the allowed range [0, t_end = 300] s"},
        {R"([{"t": -1, "set": {"active_on": false}}])", "outside the allowed range [0, t_end"},
        {R"([{"t": 20, "set": {"ks3": 0.07}}, {"t": 10, "set": {"ks3": 0.06}}])", "event 2 (t = 10 s): events must be in time order"},
        {R"([{"t": 10, "set": {"D_sea": 100}}])", "setting D_sea moves the static balance"},
        {R"([{"t": 10, "set": {"W_bit": 50000}}])", "setting W_bit moves the static balance"},
        {R"([{"t": 10, "set": {"rtol": 1e-6}}])", "cannot be changed by an event"},
        {R"([{"t": 10, "set": {"k3": null}}])", "is null"},
        {R"([{"set": {"ks3": 0.07}}])", "has no \"t\""},
        {R"([{"t": 10}])", "has no \"set\""},
        {R"([{"t": 10, "set": {}}])", "names no parameter"},
        {R"([{"t": "10", "set": {"ks3": 0.07}}])", "expected a number"},
        {R"([{"t": 10, "set": {"ks3": 0.07, "ks3": 0.08}}])", "duplicate key \"ks3\""},
        {R"({"t": 10})", "\"events\" must be an array"},
        {R"([3])", "\"events[0]\" must be an object"},
    };
    for (const Case& c : cases) {
        const std::string msg = errorOf(v2(c.events));
        EXPECT_NE(msg.find(c.expect), std::string::npos) << c.events << "\n  -> " << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
        EXPECT_EQ(msg.rfind("ex.json: ", 0), 0u) << msg;
    }
    // events need version 2
    const std::string v1 = R"({"schema_version": 1, "events": [{"t": 1, "set": {"ks3": 0.07}}]})";
    EXPECT_NE(errorOf(v1).find("\"events\" needs schema_version 2"), std::string::npos) << errorOf(v1);
    EXPECT_NE(errorOf(R"({"schema_version": 3})").find("unsupported schema_version 3"), std::string::npos);
}

// An event typed as a decimal time on the output grid ("t": 1.4) is one ulp from the sample
// time 280 * 0.005: it applies at that sample, exactly as an event at the sample time itself.
// Before, the solver was asked to step the ulp after the event and the run failed (CV_TOO_CLOSE).
TEST(Events, EventWithinRoundingOfASampleTimeAppliesAtThatSample) {
    Params p = presetById("A3").params;
    p.set(P::t_end, 10.0);
    const double dt = p[P::dt_out];
    // the decimal times of the grid 0.005 .. 10 s whose double differs from k * dt
    std::vector<double> decimal, grid;
    for (int k = 1; k <= 2000; ++k) {
        char text[32];
        std::snprintf(text, sizeof text, "%.3f", k * 0.005);
        const double t = std::stod(text);
        if (t != static_cast<double>(k) * dt) {
            decimal.push_back(t);
            grid.push_back(static_cast<double>(k) * dt);
        }
    }
    ASSERT_GT(decimal.size(), 50u);  // 1.4, 0.35, 2.3, 4.725, ...
    for (double t : {1.4, 0.35, 2.3, 4.725})
        EXPECT_NE(std::find(decimal.begin(), decimal.end(), t), decimal.end()) << t;
    // alternately off and on: keys that continue the run
    auto schedule = [](const std::vector<double>& times) {
        std::vector<ScenarioEvent> ev;
        for (std::size_t i = 0; i < times.size(); ++i)
            ev.push_back({times[i], {{P::active_on, i % 2 == 0 ? 0.0 : 1.0}}, "toggle"});
        return ev;
    };
    Collect atDecimal, atGrid;
    ASSERT_NO_THROW(atDecimal = run(p, schedule(decimal), 10.0));
    ASSERT_NO_THROW(atGrid = run(p, schedule(grid), 10.0));
    ASSERT_EQ(atDecimal.applied.size(), decimal.size());
    for (std::size_t i = 0; i < decimal.size(); ++i) EXPECT_EQ(atDecimal.applied[i].second, grid[i]) << decimal[i];
    ASSERT_EQ(atDecimal.samples.size(), atGrid.samples.size());
    for (std::size_t k = 0; k < atGrid.samples.size(); ++k) {
        ASSERT_EQ(atDecimal.samples[k].t, atGrid.samples[k].t);
        ASSERT_EQ(atDecimal.samples[k].x, atGrid.samples[k].x) << "sample " << k;
    }
}
