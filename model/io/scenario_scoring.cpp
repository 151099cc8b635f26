// The "scoring" section of scenario files (scenario_scoring.h): rules with their weights and
// limits, expected reactions to faults, read with every key checked and written back in full.
#include "model/io/scenario_scoring.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "model/io/scenario.h"
#include "model/io/scenario_values.h"

namespace heavelab::scenario_io {
namespace {

// A number >= 0 (or > 0 when positive) for a scoring key.
double scoringNumber(const Json& v, const std::string& where, const std::string& source,
                     bool positive) {
    if (!v.is_number())
        fail(source, q(where) + " has type " + typeName(v) + ", expected a number");
    const double x = v.get<double>();
    if (!std::isfinite(x) || (positive ? !(x > 0.0) : !(x >= 0.0)))
        fail(source, q(where) + " = " + valueText(v) + " is outside the allowed range " +
                         (positive ? "(0, inf)" : "[0, inf)"));
    return x;
}

RuleConfig readRule(RuleKind kind, const Json& v, const std::string& where,
                    const std::string& source) {
    if (!v.is_object()) fail(source, q(where) + " must be an object");
    RuleConfig r;
    for (const RuleConfig& d : ScoringConfig::defaultRules())
        if (d.kind == kind) r = d;
    for (const auto& item : v.items()) {
        const std::string& key = item.key();
        const Json& x = item.value();
        const std::string at = where + "." + key;
        if (key == "weight") {
            r.weight = scoringNumber(x, at, source, false);
        } else if (key == "limit") {
            r.limit = scoringNumber(x, at, source, true);
        } else if (key == "fraction" && kind == RuleKind::kStrokeHits) {
            r.fraction = scoringNumber(x, at, source, true);
            if (r.fraction > 1.0)
                fail(source, q(at) + " = " + valueText(x) + " is outside the allowed range (0, 1]");
        } else if (key == "threshold_N" && kind == RuleKind::kRopePeaks) {
            r.threshold = scoringNumber(x, at, source, true);
        } else {
            std::string allowed = "weight, limit";
            if (kind == RuleKind::kStrokeHits) allowed += ", fraction";
            if (kind == RuleKind::kRopePeaks) allowed += ", threshold_N";
            fail(source, "unknown key " + q(at) + " (allowed: " + allowed + ")");
        }
    }
    return r;
}

ActionCondition readAction(const Json& v, const std::string& where, const std::string& source) {
    if (!v.is_object()) fail(source, q(where) + " must be an object");
    ActionCondition a;
    bool hasKey = false, hasOp = false;
    const Json* valueJson = nullptr;
    std::string valueKey;
    for (const auto& item : v.items()) {
        const std::string& key = item.key();
        const Json& x = item.value();
        const std::string at = where + "." + key;
        if (key == "key") {
            if (!x.is_string()) fail(source, q(at) + " must be a string (a parameter key)");
            const ParamSpec* s = findParam(x.get_ref<const std::string&>());
            if (s == nullptr || (s->group != ParamGroup::kModel && s->group != ParamGroup::kHeave))
                fail(source, q(at) + " = " + valueText(x) +
                                 " is not a model or heave parameter (heavelab-cli params lists them)");
            a.key = s->id;
            hasKey = true;
        } else if (key == "equals" || key == "at_least" || key == "at_most") {
            if (hasOp)
                fail(source, q(at) + ": give at most one of equals, at_least, at_most");
            hasOp = true;
            a.op = key == "equals"     ? ActionCondition::Op::kEquals
                   : key == "at_least" ? ActionCondition::Op::kAtLeast
                                       : ActionCondition::Op::kAtMost;
            valueJson = &x;
            valueKey = at;
        } else {
            fail(source, "unknown key " + q(at) + " (allowed: key, equals, at_least, at_most)");
        }
    }
    if (!hasKey) fail(source, q(where) + " has no \"key\"");
    if (valueJson != nullptr) {
        Params scratch;
        if (valueJson->is_null()) fail(source, q(valueKey) + " is null; expected a value");
        readValue(scratch, paramSpec(a.key), *valueJson, valueKey, source);
        a.value = scratch[a.key];
    }
    return a;
}

}  // namespace

ScoringConfig readScoring(const Json& j, const std::string& source) {
    if (!j.is_object()) fail(source, "\"scoring\" must be an object, not " + typeName(j));
    ScoringConfig cfg;
    for (const auto& item : j.items()) {
        const std::string& key = item.key();
        const Json& v = item.value();
        const std::string at = "scoring." + key;
        if (key == "from_s") {
            cfg.fromS = scoringNumber(v, at, source, false);
        } else if (key == "wob_setpoint_N") {
            cfg.wobSetpoint = scoringNumber(v, at, source, false);
        } else if (key == "rules") {
            if (!v.is_object()) fail(source, q(at) + " must be an object");
            cfg.rules.clear();
            for (const auto& rule : v.items()) {
                const std::string& rk = rule.key();
                std::optional<RuleKind> kind;
                for (RuleKind k : {RuleKind::kWobBand, RuleKind::kLiftOffs, RuleKind::kOffBottom,
                                   RuleKind::kStrokeHits, RuleKind::kRopePeaks})
                    if (ruleName(k) == rk) kind = k;
                if (!kind)
                    fail(source, "unknown scoring rule " + q(at + "." + rk) +
                                     " (allowed: wob_band, liftoffs, off_bottom, stroke_hits, "
                                     "rope_peaks)");
                cfg.rules.push_back(readRule(*kind, rule.value(), at + "." + rk, source));
            }
            // one order wherever the rules are listed (live, replay, debrief, CLI): a JSON object's
            // keys have none, and a file written through a sorting writer comes back alphabetical
            std::stable_sort(cfg.rules.begin(), cfg.rules.end(),
                             [](const RuleConfig& a, const RuleConfig& b) { return a.kind < b.kind; });
        } else if (key == "reactions") {
            if (!v.is_array()) fail(source, q(at) + " must be an array");
            std::size_t n = 0;
            for (const Json& r : v) {
                const std::string who = at + "[" + std::to_string(n++) + "]";
                if (!r.is_object()) fail(source, q(who) + " must be an object");
                ExpectedReaction er;
                bool hasFault = false, hasAction = false;
                for (const auto& ri : r.items()) {
                    const std::string& rk = ri.key();
                    const Json& rv = ri.value();
                    const std::string rat = who + "." + rk;
                    if (rk == "fault") {
                        if (rv.is_string()) {
                            er.fault = rv.get<std::string>();
                        } else if (rv.is_number_unsigned() ||
                                   (rv.is_number_integer() && rv.get<long long>() >= 0)) {
                            er.fault = static_cast<std::size_t>(rv.get<unsigned long long>());
                        } else {
                            fail(source, q(rat) + " must be an event label (string) or an event "
                                                  "index (a whole number >= 0)");
                        }
                        hasFault = true;
                    } else if (rk == "action") {
                        er.action = readAction(rv, rat, source);
                        hasAction = true;
                    } else if (rk == "within_s") {
                        er.withinS = scoringNumber(rv, rat, source, true);
                    } else if (rk == "weight") {
                        er.weight = scoringNumber(rv, rat, source, false);
                    } else {
                        fail(source, "unknown key " + q(rat) +
                                         " (allowed: fault, action, within_s, weight)");
                    }
                }
                if (!hasFault) fail(source, q(who) + " has no \"fault\"");
                if (!hasAction) fail(source, q(who) + " has no \"action\"");
                cfg.reactions.push_back(std::move(er));
            }
        } else {
            fail(source, "unknown key " + q(at) +
                             " (allowed: from_s, wob_setpoint_N, rules, reactions)");
        }
    }
    return cfg;
}

void checkScoring(const Scenario& sc, const std::string& source) {
    if (!sc.scoring) return;
    const ScoringConfig& cfg = *sc.scoring;
    double weight = 0;
    for (const RuleConfig& r : cfg.rules) weight += r.weight;
    for (const ExpectedReaction& r : cfg.reactions) weight += r.weight;
    if (!(weight > 0))
        fail(source, "\"scoring\" weighs nothing (no rule or reaction with a weight > 0), so every run "
                     "would score 100; give one a weight");
    const double tEnd = sc.params[P::t_end];
    if (!(cfg.fromS < tEnd))
        fail(source, "\"scoring.from_s\" = " + formatValue(cfg.fromS) + " is outside the allowed range [0, t_end = " +
                         formatValue(tEnd) + ") s: nothing would be scored");
    std::string labels;
    for (const ScenarioEvent& e : sc.events)
        if (!e.label.empty() && labels.find(q(e.label)) == std::string::npos)
            labels += (labels.empty() ? "" : ", ") + q(e.label);
    for (std::size_t i = 0; i < cfg.reactions.size(); ++i) {
        const std::string who = "scoring.reactions[" + std::to_string(i) + "].fault";
        const auto& fault = cfg.reactions[i].fault;
        if (const auto* label = std::get_if<std::string>(&fault)) {
            const bool found = std::any_of(sc.events.begin(), sc.events.end(),
                                           [&](const ScenarioEvent& e) { return e.label == *label; });
            if (!found)
                fail(source, q(who) + " = " + q(*label) + " is the label of no event (" +
                                 (labels.empty() ? std::string("the events have no labels") : "labels: " + labels) + ")");
        } else if (const std::size_t n = std::get<std::size_t>(fault); n >= sc.events.size()) {
            fail(source, q(who) + " = " + std::to_string(n) + " is outside the event indices " +
                             (sc.events.empty() ? std::string("(there are no events)")
                                                : "[0, " + std::to_string(sc.events.size() - 1) + "]"));
        }
    }
}

Json scoringToJson(const ScoringConfig& cfg) {
    Json j;
    j["from_s"] = cfg.fromS;
    if (cfg.wobSetpoint) j["wob_setpoint_N"] = *cfg.wobSetpoint;
    Json rules = Json::object();
    for (const RuleConfig& r : cfg.rules) {
        Json o;
        o["weight"] = r.weight;
        o["limit"] = r.limit;
        if (r.kind == RuleKind::kStrokeHits) o["fraction"] = r.fraction;
        if (r.kind == RuleKind::kRopePeaks && r.threshold) o["threshold_N"] = *r.threshold;
        rules[std::string(ruleName(r.kind))] = std::move(o);
    }
    j["rules"] = std::move(rules);
    Json reactions = Json::array();
    for (const ExpectedReaction& r : cfg.reactions) {
        Json o;
        if (const auto* label = std::get_if<std::string>(&r.fault)) o["fault"] = *label;
        else o["fault"] = std::get<std::size_t>(r.fault);
        Json a;
        a["key"] = std::string(paramSpec(r.action.key).key);
        Params one;
        one.setRaw(r.action.key, r.action.value);
        const Json value = valueToJson(one, paramSpec(r.action.key));
        switch (r.action.op) {
            case ActionCondition::Op::kAnyChange: break;
            case ActionCondition::Op::kEquals: a["equals"] = value; break;
            case ActionCondition::Op::kAtLeast: a["at_least"] = value; break;
            case ActionCondition::Op::kAtMost: a["at_most"] = value; break;
        }
        o["action"] = std::move(a);
        o["within_s"] = r.withinS;
        o["weight"] = r.weight;
        reactions.push_back(std::move(o));
    }
    j["reactions"] = std::move(reactions);
    return j;
}

}  // namespace heavelab::scenario_io
