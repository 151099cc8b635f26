// Scoring an exercise: rules over a run, each with a weight (its maximum points) and a
// limit, fed sample by sample so a GUI can show the score live.
//
//   wob_band     value v = fraction of scored time with |F_c - setpoint| <= limit (N);
//                points = weight * v
//   liftoffs     v = number of lift-offs (as the metric: F_c,k > 0, F_c,k+1 <= 0);
//                points = weight * max(0, 1 - v / limit)
//   off_bottom   v = time with F_c <= 0 (s);                   points as liftoffs
//   stroke_hits  v = entries into |s| >= fraction * stroke_max/2; points as liftoffs
//   rope_peaks   v = excursions of T2 above threshold (N);      points as liftoffs
//   reaction     per expected reaction: v = time (s) from the fault to the first trainee action
//                that meets its condition; points = weight for v <= within_s, falling linearly to
//                0 at 2 within_s, 0 without such an action; a fault that never happened makes the
//                rule void (maximum 0: not counted)
//
//   score = 100 * sum(points) / sum(max points)   (0..100)
//
// "Scored time" is the samples with t >= from (from_s; each sample counts the interval since the
// one before it). The setpoint is scoring.wobSetpoint if the exercise fixes one, else
// wobSetpoint(params now) (wob_setpoint.h), following events and edits.
//
// Scenario section (schema version 2), all keys optional, SI units:
//   "scoring": {
//     "from_s": 30, "wob_setpoint_N": 60000,
//     "rules": { "wob_band": {"weight": 40, "limit": 10000},
//                "liftoffs": {"weight": 15, "limit": 10},
//                "off_bottom": {"weight": 15, "limit": 5},
//                "stroke_hits": {"weight": 10, "limit": 3, "fraction": 0.9},
//                "rope_peaks": {"weight": 10, "limit": 3, "threshold_N": 1.38e6} },
//     "reactions": [ {"fault": "actuator failure", "action": {"key": "active_on", "equals": true},
//                     "within_s": 30, "weight": 20} ] }
// "rules" absent: all five with the defaults (ScoringConfig::defaultRules: wob_band weight 40,
// limit 10 kN; liftoffs 15 / 10; off_bottom 15 / 5 s; stroke_hits 15 / 3 at 0.9; rope_peaks
// 15 / 3 at 1.1 T2_bal); present: only the rules it lists count, keys it omits take those
// defaults. A reaction defaults to within_s 30, weight 20.
// "fault" is an event label (the first instructor event with it) or an index into "events".
// "action": "key" and at most one of "equals", "at_least", "at_most" (none: any change of key).
// Trainee actions are events with "by": "trainee" (events.h) or live edits the GUI reports.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "model/run/events.h"
#include "model/physics/params.h"
#include "model/physics/signals.h"

namespace heavelab {

enum class RuleKind { kWobBand, kLiftOffs, kOffBottom, kStrokeHits, kRopePeaks };

struct RuleConfig {
    RuleKind kind = RuleKind::kWobBand;
    double weight = 0;           // max points, >= 0
    double limit = 0;            // > 0; meaning per rule (above)
    double fraction = 0.9;       // stroke_hits: of stroke_max/2, in (0, 1]
    std::optional<double> threshold;  // rope_peaks: N; absent = 1.1 x static rope load T2_bal
    bool operator==(const RuleConfig&) const = default;
};

struct ActionCondition {
    enum class Op { kAnyChange, kEquals, kAtLeast, kAtMost };
    P key = P::active_on;
    Op op = Op::kAnyChange;
    double value = 0;
    bool matches(P k, double v) const;
    bool operator==(const ActionCondition&) const = default;
};

struct ExpectedReaction {
    std::variant<std::string, std::size_t> fault;  // event label or index into the events
    ActionCondition action;
    double withinS = 30;         // s, > 0
    double weight = 20;          // max points
    bool operator==(const ExpectedReaction&) const = default;
};

struct ScoringConfig {
    double fromS = 0;                        // s
    std::optional<double> wobSetpoint;       // N; absent = follows the parameters
    std::vector<RuleConfig> rules = defaultRules();  // in RuleKind order (read so from a file)
    std::vector<ExpectedReaction> reactions;

    static std::vector<RuleConfig> defaultRules();
    bool operator==(const ScoringConfig&) const = default;
};

std::string_view ruleName(RuleKind k);  // "wob_band", ...

struct RuleScore {
    std::string name;      // "wob_band", ..., "reaction: actuator failure"
    double value = 0;      // NaN: no value (a reaction that never came)
    std::string unit;      // "-", "count", "s"
    double points = 0;
    double maxPoints = 0;
};

struct ScoreReport {
    double score = 0;      // 0..100 (100 with no rule that counts)
    std::vector<RuleScore> rules;
};

// Scores one run. Feed onSample for every output sample and onEvent for every applied event
// (instructor or trainee; a SampleSink's onScheduledEvent) and for every live edit (as an event
// with by = kTrainee for the trainee's controls). report() may be called at any time (live).
class Scorer {
public:
    // events: the exercise's events (for "fault" given as an index). Throws std::invalid_argument
    // for a bad config (weights < 0, limits <= 0, an index past the events).
    Scorer(ScoringConfig config, const Params& start, std::vector<ScenarioEvent> events = {});
    void onSample(const Sample& s);
    void onEvent(const ScenarioEvent& e, double t);
    ScoreReport report() const;
    const ScoringConfig& config() const { return config_; }

private:
    ScoringConfig config_;
    std::vector<ScenarioEvent> events_;
    Params params_;
    double setpoint_ = 0, strokeHalf_ = 0, ropeStatic_ = 0;
    // running values
    bool started_ = false;
    double tPrev_ = 0, bitPrev_ = 0, scoredTime_ = 0, inBand_ = 0, offBottom_ = 0;
    long liftOffs_ = 0;
    std::vector<long> hits_;       // per rule: stroke / rope excursions
    std::vector<bool> above_;      // per rule: currently beyond its threshold
    std::vector<std::optional<double>> faultT_;     // per reaction: when its fault happened
    std::vector<std::optional<double>> reactionT_;  // per reaction: when it was answered
    long eventCount_ = 0;
    void updateConstants();
    double bandLimit() const;
};

// {"score": .., "rules": [{"name": .., "value": .. (null if none), "unit": .., "points": ..,
//  "max_points": ..}, ...]} with a trailing newline.
std::string scoreReportToJson(const ScoreReport& r);

// Runs a scenario's params and events to t_end and scores it (headless assessment, the CLI).
ScoreReport scoreRun(const Params& start, const std::vector<ScenarioEvent>& events,
                     const ScoringConfig& config);

}  // namespace heavelab
