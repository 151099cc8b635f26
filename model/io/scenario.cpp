// Scenario files: JSON <-> Scenario with nlohmann-json. Format in scenario.h. Hostile input is
// bounded: nesting depth, file size, duplicate keys and trailing text are refused, and every
// echoed key or value is shortened (text_limits.h).
#include "model/io/scenario.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <set>
#include <stdexcept>
#include <system_error>
#include <vector>

#include "model/util/output_file.h"
#include "model/util/text_limits.h"

namespace heavelab {
namespace detail {
const std::vector<std::pair<std::string_view, std::string_view>>& presetFiles();
const std::vector<std::pair<std::string_view, std::string_view>>& exerciseFiles();
const std::vector<std::pair<std::string_view, std::string_view>>& exerciseAnswerFiles();
}

namespace {

using Json = nlohmann::ordered_json;

constexpr std::array<ParamGroup, 4> kSections{ParamGroup::kModel, ParamGroup::kHeave,
                                              ParamGroup::kSolver, ParamGroup::kMetrics};

[[noreturn]] void fail(const std::string& source, const std::string& what) {
    throw std::invalid_argument(shortenForMessage(source) + ": " + what);
}

// A key or value of the file, as it may appear in a message.
std::string q(std::string_view text) {
    std::string s = "\"";  // appended, not operator+: GCC 12 warns falsely (-Wrestrict)
    s.append(shortenForMessage(text, kMessageFieldChars)).append("\"");
    return s;
}

// A value for a message: numbers, booleans and null as JSON, anything else by its type (a
// dump of a nested value is unbounded in size and recursion depth).
std::string valueText(const nlohmann::ordered_json& v) {
    if (v.is_primitive() && !v.is_string()) return shortenForMessage(v.dump(), kMessageFieldChars);
    if (v.is_string()) return q(v.get_ref<const std::string&>());
    return std::string("(") + v.type_name() + ")";
}

// A scenario is two levels deep; anything much deeper is hostile or a mistake.
constexpr int kMaxDepth = 32;

// Parses with nesting and duplicate-key checks (nlohmann-json keeps the last of duplicate
// keys silently). Throws std::invalid_argument via fail().
nlohmann::ordered_json parseChecked(std::string_view text, const std::string& source) {
    // nlohmann-json's lexer takes a NUL byte for the end of the input, so "{...}\0garbage"
    // would pass as valid; no JSON text contains a raw NUL
    if (const auto nul = text.find('\0'); nul != std::string_view::npos)
        fail(source, "malformed JSON: NUL byte at offset " + std::to_string(nul));
    std::vector<std::set<std::string>> keysOfOpenObjects;
    std::vector<std::string> path;
    auto cb = [&](int depth, nlohmann::ordered_json::parse_event_t ev,
                  nlohmann::ordered_json& parsed) -> bool {
        using E = nlohmann::ordered_json::parse_event_t;
        switch (ev) {
            case E::object_start:
            case E::array_start:
                if (depth >= kMaxDepth)
                    fail(source, "malformed JSON: nested deeper than " + std::to_string(kMaxDepth) +
                                     " levels");
                if (ev == E::object_start) keysOfOpenObjects.emplace_back();
                break;
            case E::object_end:
                if (!keysOfOpenObjects.empty()) keysOfOpenObjects.pop_back();
                break;
            case E::key:
                if (!keysOfOpenObjects.empty() &&
                    !keysOfOpenObjects.back().insert(parsed.get<std::string>()).second)
                    fail(source, "duplicate key " + q(parsed.get_ref<const std::string&>()) +
                                     " (each key may appear once per object)");
                break;
            default: break;
        }
        return true;
    };
    try {
        // strict: the whole text must be one JSON value (trailing text is an error)
        return nlohmann::ordered_json::parse(text.begin(), text.end(), cb, true, false);
    } catch (const nlohmann::json::exception& e) {  // parse errors, number overflow
        fail(source, "malformed JSON: " + shortenForMessage(e.what()));
    }
}

std::string typeName(const Json& v) { return v.type_name(); }

std::string allowedText(const ParamSpec& s) {
    switch (s.kind) {
        case ParamKind::kBool: return "true/false";
        case ParamKind::kChoice: return "\"regular\" or \"jonswap\"";
        case ParamKind::kInt: return "a whole number";
        case ParamKind::kReal: return s.derivable ? "a number or null (derived)" : "a number";
    }
    return "?";
}

void readValue(Params& p, const ParamSpec& s, const Json& v, const std::string& where,
               const std::string& source) {
    try {
        if (v.is_null()) {
            if (!s.derivable)
                fail(source, q(where) + " is null, but it must be " + allowedText(s));
            p.unset(s.id);
            return;
        }
        switch (s.kind) {
            case ParamKind::kBool:
                if (v.is_boolean()) return p.set(s.id, v.get<bool>() ? 1.0 : 0.0);
                if (v.is_number()) return p.set(s.id, v.get<double>());
                break;
            case ParamKind::kChoice:
                if (v.is_string()) return p.setFromString(s.key, v.get<std::string>());
                break;
            case ParamKind::kInt:
            case ParamKind::kReal:
                if (v.is_number()) return p.set(s.id, v.get<double>());
                break;
        }
        fail(source, q(where) + " has type " + typeName(v) + ", expected " + allowedText(s));
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        if (msg.rfind(shortenForMessage(source) + ":", 0) == 0) throw;
        fail(source, q(where) + ": " + msg);
    }
}

Json valueToJson(const Params& p, const ParamSpec& s) {
    if (s.derivable && !p.isSet(s.id)) return nullptr;
    const double v = p[s.id];
    switch (s.kind) {
        case ParamKind::kBool: return v != 0.0;
        case ParamKind::kChoice: return std::string(paramChoices(s.id)[static_cast<std::size_t>(v)]);
        case ParamKind::kInt: return static_cast<long long>(v);
        case ParamKind::kReal: return v;
    }
    return nullptr;
}

// "events": [{"t": .., "set": {key: value, ...}, "label": ".."}, ...]. Values are read exactly
// as in the model/heave sections (readValue); keys of other sections and null are refused.
std::vector<ScenarioEvent> readEvents(const Json& arr, const Params& base,
                                      const std::string& source) {
    std::vector<ScenarioEvent> out;
    std::size_t n = 0;
    for (const Json& ev : arr) {
        ++n;
        const std::string who = "events[" + std::to_string(n - 1) + "]";
        if (!ev.is_object()) fail(source, q(who) + " must be an object, not " + typeName(ev));
        ScenarioEvent e;
        bool hasT = false, hasSet = false;
        for (const auto& item : ev.items()) {
            const std::string& key = item.key();
            const Json& v = item.value();
            if (key == "t") {
                if (!v.is_number())
                    fail(source, q(who + ".t") + " has type " + typeName(v) + ", expected a number (s)");
                e.t = v.get<double>();
                hasT = true;
            } else if (key == "label") {
                if (!v.is_string()) fail(source, q(who + ".label") + " must be a string");
                e.label = v.get<std::string>();
            } else if (key == "by") {
                if (!v.is_string() || (v.get_ref<const std::string&>() != "trainee" &&
                                       v.get_ref<const std::string&>() != "instructor"))
                    fail(source, q(who + ".by") + " is " + valueText(v) +
                                     ", expected \"instructor\" or \"trainee\"");
                e.by = v.get_ref<const std::string&>() == "trainee" ? EventSource::kTrainee
                                                                    : EventSource::kInstructor;
            } else if (key == "set") {
                if (!v.is_object()) fail(source, q(who + ".set") + " must be an object");
                hasSet = true;
                for (const auto& [pk, pv] : v.items()) {
                    const ParamSpec* s = findParam(pk);
                    const std::string where = who + ".set." + pk;
                    if (s == nullptr)
                        fail(source, "unknown parameter " + q(where) +
                                         " (heavelab-cli params lists them)");
                    if (s->group != ParamGroup::kModel && s->group != ParamGroup::kHeave)
                        fail(source, "parameter " + q(where) + " of section \"" +
                                         std::string(groupName(s->group)) +
                                         "\" cannot be changed by an event (only model and heave keys)");
                    if (pv.is_null())
                        fail(source, q(where) + " is null; an event sets a value, it cannot "
                                                "return a key to derived");
                    Params scratch = base;
                    readValue(scratch, *s, pv, where, source);
                    e.set.emplace_back(s->id, scratch[s->id]);
                }
            } else {
                fail(source, "unknown key " + q(who + "." + key) + " (allowed: t, set, label, by)");
            }
        }
        if (!hasT) fail(source, q(who) + " has no \"t\" (s)");
        if (!hasSet) fail(source, q(who) + " has no \"set\"");
        out.push_back(std::move(e));
    }
    return out;
}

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

// "scoring": {...} (scoring.h). Unknown keys refused with the key named.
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

}  // namespace

Scenario parseScenario(std::string_view text, const std::string& source) {
    const Json j = parseChecked(text, source);
    if (!j.is_object()) fail(source, "the top level must be a JSON object, not " + typeName(j));
    if (!j.contains("schema_version"))
        fail(source, "missing \"schema_version\" (this HeaveLab reads version " +
                         std::to_string(kSchemaVersion) + ")");
    const Json& ver = j["schema_version"];
    if (!ver.is_number_integer() ||
        (ver.get<long long>() != kSchemaVersion && ver.get<long long>() != kSchemaVersionEvents))
        fail(source, "unsupported schema_version " + valueText(ver) +
                         " (this HeaveLab reads versions " + std::to_string(kSchemaVersion) +
                         " and " + std::to_string(kSchemaVersionEvents) + ")");
    const long long version = ver.get<long long>();

    Scenario sc;
    const Json* eventsJson = nullptr;
    for (const auto& item : j.items()) {
        // named copies, not structured bindings: clang 14 cannot capture those in a lambda
        const std::string& key = item.key();
        const Json& value = item.value();
        if (key == "schema_version") continue;
        if (key == "id" || key == "title" || key == "description") {
            if (!value.is_string()) fail(source, q(key) + " must be a string");
            (key == "id" ? sc.id : key == "title" ? sc.title : sc.description) = value.get<std::string>();
            continue;
        }
        if (key == "events") {
            if (version < kSchemaVersionEvents)
                fail(source, "\"events\" needs schema_version " +
                                 std::to_string(kSchemaVersionEvents) + " (the file says " +
                                 std::to_string(version) + ")");
            if (!value.is_array()) fail(source, "\"events\" must be an array, not " + typeName(value));
            eventsJson = &value;
            continue;
        }
        if (key == "scoring") {
            if (version < kSchemaVersionEvents)
                fail(source, "\"scoring\" needs schema_version " +
                                 std::to_string(kSchemaVersionEvents) + " (the file says " +
                                 std::to_string(version) + ")");
            sc.scoring = readScoring(value, source);
            continue;
        }
        const ParamSpec* run = findParam(key);
        if (run != nullptr && run->group == ParamGroup::kRun) {
            readValue(sc.params, *run, value, key, source);
            continue;
        }
        const auto sec = std::find_if(kSections.begin(), kSections.end(),
                                      [&](ParamGroup g) { return groupName(g) == key; });
        if (sec == kSections.end())
            fail(source, "unknown top-level key " + q(key) +
                             " (allowed: schema_version, id, title, description, model, heave, "
                             "solver, metrics, t_end, events, scoring)");
        if (!value.is_object()) fail(source, q(key) + " must be an object");
        for (const auto& [pk, pv] : value.items()) {
            const ParamSpec* s = findParam(pk);
            const std::string where = key + "." + pk;
            if (s == nullptr)
                fail(source, "unknown parameter " + q(where) + " (heavelab-cli params lists them)");
            if (s->group != *sec)
                fail(source, "parameter " + q(where) + " belongs in section \"" +
                                 std::string(groupName(s->group)) + "\"");
            readValue(sc.params, *s, pv, where, source);
        }
    }
    try {
        sc.params.validate();
    } catch (const std::invalid_argument& e) {
        fail(source, e.what());
    }
    if (eventsJson != nullptr) {
        sc.events = readEvents(*eventsJson, sc.params, source);
        try {
            validateEvents(sc.params, sc.events);
        } catch (const std::invalid_argument& e) {
            fail(source, e.what());
        }
    }
    return sc;
}

Scenario loadScenarioFile(const std::filesystem::path& path) {
    const std::string name = shortenForMessage(path.string());
    if (path.empty()) throw std::invalid_argument("scenario file: empty file name");
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw std::invalid_argument(name + ": is a directory, not a scenario file");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument(name + ": cannot open the scenario file");
    // bounded read: /dev/zero or a huge file must not eat the memory
    std::string text(kMaxScenarioBytes + 1, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    text.resize(static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxScenarioBytes)
        throw std::invalid_argument(name + ": larger than " +
                                    std::to_string(kMaxScenarioBytes / (1024 * 1024)) +
                                    " MiB, not a scenario file (they are a few kB)");
    if (in.bad()) throw std::invalid_argument(name + ": read error");
    Scenario sc = parseScenario(text, path.string());
    if (sc.id.empty()) sc.id = path.stem().string();
    return sc;
}

std::string scenarioToJson(const Scenario& sc) {
    Json j;
    j["schema_version"] =
        sc.events.empty() && !sc.scoring ? kSchemaVersion : kSchemaVersionEvents;
    j["id"] = sc.id;
    j["title"] = sc.title;
    j["description"] = sc.description;
    for (ParamGroup g : kSections) {
        Json sec = Json::object();
        for (const auto& s : paramTable())
            if (s.group == g) sec[std::string(s.key)] = valueToJson(sc.params, s);
        j[std::string(groupName(g))] = std::move(sec);
    }
    j["t_end"] = sc.params[P::t_end];
    if (!sc.events.empty()) {
        Json arr = Json::array();
        for (const ScenarioEvent& e : sc.events) {
            Json ev;
            ev["t"] = e.t;
            Json set = Json::object();
            for (const auto& [k, v] : e.set) {
                Params one;
                one.setRaw(k, v);
                set[std::string(paramSpec(k).key)] = valueToJson(one, paramSpec(k));
            }
            ev["set"] = std::move(set);
            if (!e.label.empty()) ev["label"] = e.label;
            if (e.by == EventSource::kTrainee) ev["by"] = "trainee";
            arr.push_back(std::move(ev));
        }
        j["events"] = std::move(arr);
    }
    if (sc.scoring) j["scoring"] = scoringToJson(*sc.scoring);
    return j.dump(2) + "\n";
}

void saveScenarioFile(const Scenario& sc, const std::filesystem::path& path) {
    writeFileAtomically(path, scenarioToJson(sc));  // OutputError is a std::runtime_error
}

std::span<const Scenario> presets() {
    // in the order of the preset list in resources/CMakeLists.txt, which embeds them
    static const std::vector<Scenario> all = [] {
        std::vector<Scenario> v;
        for (const auto& [name, text] : detail::presetFiles())
            v.push_back(parseScenario(text, "resources/scenarios/" + std::string(name)));
        return v;
    }();
    return all;
}

const Scenario& presetById(std::string_view id) {
    std::string ids;
    for (const auto& s : presets()) {
        if (s.id == id) return s;
        ids += (ids.empty() ? "" : ", ") + s.id;
    }
    if (id.empty()) throw std::invalid_argument("empty preset id (available: " + ids + ")");
    throw std::invalid_argument("unknown preset '" + shortenForMessage(id, kMessageFieldChars) +
                                "' (available: " + ids + ")");
}

namespace {
std::vector<Scenario> loadEmbedded(
    const std::vector<std::pair<std::string_view, std::string_view>>& files, const std::string& dir) {
    std::vector<Scenario> v;
    for (const auto& [name, text] : files) v.push_back(parseScenario(text, dir + std::string(name)));
    std::stable_sort(v.begin(), v.end(), [](const Scenario& a, const Scenario& b) { return a.id < b.id; });
    return v;
}

const Scenario& byId(std::span<const Scenario> all, std::string_view id, const char* what) {
    std::string ids;
    for (const auto& s : all) {
        if (s.id == id) return s;
        ids += (ids.empty() ? "" : ", ") + s.id;
    }
    throw std::invalid_argument(std::string("unknown ") + what + " '" +
                                shortenForMessage(id, kMessageFieldChars) + "' (available: " + ids +
                                ")");
}
}  // namespace

std::span<const Scenario> exercises() {
    static const std::vector<Scenario> all =
        loadEmbedded(detail::exerciseFiles(), "resources/exercises/");
    return all;
}

const Scenario& exerciseById(std::string_view id) { return byId(exercises(), id, "exercise"); }

const Scenario& exerciseAnswerById(std::string_view id) {
    static const std::vector<Scenario> all =
        loadEmbedded(detail::exerciseAnswerFiles(), "resources/exercises/answers/");
    return byId(all, id, "exercise");
}

}  // namespace heavelab
