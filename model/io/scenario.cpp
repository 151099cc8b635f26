// Scenario schema (scenario.h): the top level of a scenario file, its metadata and parameter
// sections, read with every key checked and written with every key listed. Checked JSON
// reading, values, events and scoring live in the scenario_* files beside this one.
#include "model/io/scenario.h"

#include <algorithm>
#include <array>
#include <stdexcept>

#include "model/io/scenario_events.h"
#include "model/io/scenario_json.h"
#include "model/io/scenario_scoring.h"
#include "model/io/scenario_values.h"

namespace heavelab {
namespace {

using namespace scenario_io;

constexpr std::array<ParamGroup, 4> kSections{ParamGroup::kModel, ParamGroup::kHeave,
                                              ParamGroup::kSolver, ParamGroup::kMetrics};

}  // namespace

Scenario parseScenario(std::string_view text, const std::string& source,
                       const std::filesystem::path& baseDir) {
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
            const std::string where = key + "." + pk;
            if (*sec == ParamGroup::kHeave && findPathParam(pk) != nullptr) {
                if (!pv.is_string())
                    fail(source, q(where) + " has type " + typeName(pv) + ", expected a file name");
                const std::filesystem::path file(pv.get<std::string>());
                try {
                    sc.params.setPath(pk, file.empty() || file.is_absolute() ? file : baseDir / file);
                } catch (const std::invalid_argument& e) {
                    fail(source, q(where) + ": " + e.what());
                }
                continue;
            }
            const ParamSpec* s = findParam(pk);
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

void checkScenarioScoring(const Scenario& sc, const std::string& source) { checkScoring(sc, source); }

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
        if (g == ParamGroup::kHeave)
            for (const auto& f : pathParamTable())
                if (!sc.params.path(f.key).empty()) sec[std::string(f.key)] = sc.params.path(f.key);
        j[std::string(groupName(g))] = std::move(sec);
    }
    j["t_end"] = sc.params[P::t_end];
    if (!sc.events.empty()) j["events"] = eventsToJson(sc.events);
    if (sc.scoring) j["scoring"] = scoringToJson(*sc.scoring);
    return j.dump(2) + "\n";
}

}  // namespace heavelab
