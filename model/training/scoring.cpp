// Scoring rules over a run (definitions in scoring.h): sample-by-sample accumulation, the
// points of each rule and the 0-100 score.
#include "model/training/scoring.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/physics/model_setup.h"
#include "model/run/simulation.h"
#include "model/training/wob_setpoint.h"

namespace heavelab {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Linear from full points at 0 to none at the limit.
double fallingPoints(double weight, double value, double limit) {
    return weight * std::max(0.0, 1.0 - value / limit);
}

std::string reactionName(const ExpectedReaction& r) {
    if (const auto* label = std::get_if<std::string>(&r.fault)) return "reaction: " + *label;
    return "reaction: event " + std::to_string(std::get<std::size_t>(r.fault));
}

std::string unitOf(RuleKind k) {
    switch (k) {
        case RuleKind::kWobBand: return std::string(1, '-');
        case RuleKind::kOffBottom: return std::string(1, 's');
        default: return std::string("count");
    }
}

}  // namespace

bool ActionCondition::matches(P k, double v) const {
    if (k != key) return false;
    switch (op) {
        case Op::kAnyChange: return true;
        case Op::kEquals: return v == value;
        case Op::kAtLeast: return v >= value;
        case Op::kAtMost: return v <= value;
    }
    return false;
}

std::vector<RuleConfig> ScoringConfig::defaultRules() {
    return {
        {RuleKind::kWobBand, 40, 10000, 0.9, std::nullopt},
        {RuleKind::kLiftOffs, 15, 10, 0.9, std::nullopt},
        {RuleKind::kOffBottom, 15, 5, 0.9, std::nullopt},
        {RuleKind::kStrokeHits, 15, 3, 0.9, std::nullopt},
        {RuleKind::kRopePeaks, 15, 3, 0.9, std::nullopt},
    };
}

std::string_view ruleName(RuleKind k) {
    switch (k) {
        case RuleKind::kWobBand: return "wob_band";
        case RuleKind::kLiftOffs: return "liftoffs";
        case RuleKind::kOffBottom: return "off_bottom";
        case RuleKind::kStrokeHits: return "stroke_hits";
        case RuleKind::kRopePeaks: return "rope_peaks";
    }
    return "?";
}

Scorer::Scorer(ScoringConfig config, const Params& start, std::vector<ScenarioEvent> events)
    : config_(std::move(config)), events_(std::move(events)), params_(start) {
    for (const RuleConfig& r : config_.rules) {
        const std::string who = "scoring rule \"" + std::string(ruleName(r.kind)) + "\"";
        if (!(r.weight >= 0.0 && std::isfinite(r.weight)))
            throw std::invalid_argument(who + ": weight must be a number >= 0");
        if (!(r.limit > 0.0 && std::isfinite(r.limit)))
            throw std::invalid_argument(who + ": limit must be a number > 0");
        if (r.kind == RuleKind::kStrokeHits && !(r.fraction > 0.0 && r.fraction <= 1.0))
            throw std::invalid_argument(who + ": fraction must lie in (0, 1]");
        if (r.threshold && !(*r.threshold > 0.0 && std::isfinite(*r.threshold)))
            throw std::invalid_argument(who + ": threshold_N must be a number > 0");
    }
    for (const ExpectedReaction& r : config_.reactions) {
        const std::string who = "scoring " + reactionName(r);
        if (const auto* i = std::get_if<std::size_t>(&r.fault); i != nullptr && *i >= events_.size())
            throw std::invalid_argument(who + ": fault index is past the " +
                                        std::to_string(events_.size()) + " events");
        if (!(r.withinS > 0.0 && std::isfinite(r.withinS)))
            throw std::invalid_argument(who + ": within_s must be a number > 0");
        if (!(r.weight >= 0.0 && std::isfinite(r.weight)))
            throw std::invalid_argument(who + ": weight must be a number >= 0");
    }
    hits_.assign(config_.rules.size(), 0);
    above_.assign(config_.rules.size(), false);
    faultT_.assign(config_.reactions.size(), std::nullopt);
    reactionT_.assign(config_.reactions.size(), std::nullopt);
    updateConstants();
}

void Scorer::updateConstants() {
    const ModelConstants c = buildModelConstants(params_);
    setpoint_ = config_.wobSetpoint ? *config_.wobSetpoint : wobSetpoint(params_, c);
    strokeHalf_ = 0.5 * c.strokeMax;
    ropeStatic_ = c.bal.T2;
}

void Scorer::onEvent(const ScenarioEvent& e, double t) {
    try {
        Params next = applyEvent(params_, e);
        const Params old = params_;
        params_ = std::move(next);
        try {
            updateConstants();
        } catch (const std::invalid_argument&) {
            params_ = old;  // the simulation refused it too; keep scoring on what runs
        }
    } catch (const std::invalid_argument&) {
    }
    for (std::size_t i = 0; i < config_.reactions.size(); ++i) {
        const ExpectedReaction& r = config_.reactions[i];
        if (e.by == EventSource::kInstructor) {
            if (faultT_[i]) continue;
            bool hit = false;
            if (const auto* label = std::get_if<std::string>(&r.fault)) hit = e.label == *label;
            else hit = e == events_[std::get<std::size_t>(r.fault)];
            if (hit) faultT_[i] = t;
        } else if (faultT_[i] && !reactionT_[i] && t >= *faultT_[i]) {
            for (const auto& [k, v] : e.set)
                if (r.action.matches(k, v)) reactionT_[i] = t;
        }
    }
}

void Scorer::onSample(const Sample& smp) {
    const Signals& s = smp.s;
    const double dt = started_ ? smp.t - tPrev_ : 0.0;
    const bool scored = smp.t >= config_.fromS;
    for (std::size_t i = 0; i < config_.rules.size(); ++i) {
        const RuleConfig& r = config_.rules[i];
        bool beyond = false;
        if (r.kind == RuleKind::kStrokeHits) beyond = std::abs(s.stroke) >= r.fraction * strokeHalf_;
        else if (r.kind == RuleKind::kRopePeaks)
            beyond = s.ropeLoad >= (r.threshold ? *r.threshold : 1.1 * ropeStatic_);
        else continue;
        if (scored && beyond && !above_[i]) ++hits_[i];
        above_[i] = beyond;
    }
    if (scored) {
        scoredTime_ += dt;
        if (std::abs(s.bitLoad - setpoint_) <= bandLimit()) inBand_ += dt;
        if (s.bitLoad <= 0.0) offBottom_ += dt;
        if (started_ && bitPrev_ > 0.0 && s.bitLoad <= 0.0) ++liftOffs_;
    }
    started_ = true;
    tPrev_ = smp.t;
    bitPrev_ = s.bitLoad;
}

double Scorer::bandLimit() const {
    for (const RuleConfig& r : config_.rules)
        if (r.kind == RuleKind::kWobBand) return r.limit;
    return 0.0;
}

ScoreReport Scorer::report() const {
    ScoreReport out;
    double sum = 0, max = 0;
    for (std::size_t i = 0; i < config_.rules.size(); ++i) {
        const RuleConfig& r = config_.rules[i];
        // units set by construction: GCC 12 warns falsely (-Wrestrict) on rs.unit = "..."
        RuleScore rs{std::string(ruleName(r.kind)), 0.0, unitOf(r.kind), 0.0, r.weight};
        switch (r.kind) {
            case RuleKind::kWobBand:
                rs.value = scoredTime_ > 0.0 ? inBand_ / scoredTime_ : kNaN;
                rs.points = scoredTime_ > 0.0 ? r.weight * rs.value : r.weight;
                break;
            case RuleKind::kLiftOffs:
                rs.value = static_cast<double>(liftOffs_);
                rs.points = fallingPoints(r.weight, rs.value, r.limit);
                break;
            case RuleKind::kOffBottom:
                rs.value = offBottom_;
                rs.points = fallingPoints(r.weight, rs.value, r.limit);
                break;
            case RuleKind::kStrokeHits:
            case RuleKind::kRopePeaks:
                rs.value = static_cast<double>(hits_[i]);
                rs.points = fallingPoints(r.weight, rs.value, r.limit);
                break;
        }
        sum += rs.points;
        max += rs.maxPoints;
        out.rules.push_back(std::move(rs));
    }
    for (std::size_t i = 0; i < config_.reactions.size(); ++i) {
        const ExpectedReaction& r = config_.reactions[i];
        // aggregate, not rs.unit = "s": GCC 12 warns falsely (-Wrestrict) on that assignment
        RuleScore rs{reactionName(r), kNaN, std::string(1, 's'), 0.0, 0.0};
        if (faultT_[i]) {
            rs.maxPoints = r.weight;
            if (reactionT_[i]) {
                rs.value = *reactionT_[i] - *faultT_[i];
                const double late = std::max(0.0, rs.value - r.withinS);
                rs.points = fallingPoints(r.weight, late, r.withinS);
            }
        }
        sum += rs.points;
        max += rs.maxPoints;
        out.rules.push_back(std::move(rs));
    }
    out.score = max > 0.0 ? 100.0 * sum / max : 100.0;
    return out;
}

std::string scoreReportToJson(const ScoreReport& r) {
    using Json = nlohmann::ordered_json;
    auto num = [](double v) -> Json { return std::isfinite(v) ? Json(v) : Json(nullptr); };
    Json j;
    j["score"] = num(r.score);
    Json rules = Json::array();
    for (const RuleScore& s : r.rules) {
        Json o;
        o["name"] = s.name;
        o["value"] = num(s.value);
        o["unit"] = s.unit;
        o["points"] = num(s.points);
        o["max_points"] = num(s.maxPoints);
        rules.push_back(std::move(o));
    }
    j["rules"] = std::move(rules);
    return j.dump(2) + "\n";
}

namespace {
struct ScoringSink : SampleSink {
    Scorer& scorer;
    explicit ScoringSink(Scorer& s) : scorer(s) {}
    void onSample(const Sample& s) override { scorer.onSample(s); }
    void onScheduledEvent(const ScenarioEvent& e, double t) override { scorer.onEvent(e, t); }
};
}  // namespace

ScoreReport scoreRun(const Params& start, const std::vector<ScenarioEvent>& events,
                     const ScoringConfig& config) {
    Scorer scorer(config, start, events);
    ScoringSink sink(scorer);
    runToEnd(start, events, sink);
    return scorer.report();
}

}  // namespace heavelab
