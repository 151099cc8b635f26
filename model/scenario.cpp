// Scenario files: JSON <-> Scenario with nlohmann-json. Format in scenario.h.
#include "scenario.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

namespace heavelab {
namespace detail {
const std::vector<std::pair<std::string_view, std::string_view>>& presetFiles();
}

namespace {

using Json = nlohmann::ordered_json;

constexpr std::array<ParamGroup, 4> kSections{ParamGroup::kModel, ParamGroup::kHeave,
                                              ParamGroup::kSolver, ParamGroup::kMetrics};
// Spec section 11 order.
constexpr std::array<std::string_view, 12> kPresetOrder{"P0", "A1", "A2", "A3", "A4", "A5",
                                                        "A6", "I1", "I2", "L1", "K0", "J1"};

[[noreturn]] void fail(const std::string& source, const std::string& what) {
    throw std::invalid_argument(source + ": " + what);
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
                fail(source, where + " is null, but it must be " + allowedText(s));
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
        fail(source, where + " has type " + typeName(v) + ", expected " + allowedText(s));
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        if (msg.rfind(source + ":", 0) == 0) throw;
        fail(source, where + ": " + msg);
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

}  // namespace

Scenario parseScenario(std::string_view text, const std::string& source) {
    Json j;
    try {
        j = Json::parse(text.begin(), text.end());
    } catch (const nlohmann::json::exception& e) {  // parse errors, number overflow
        fail(source, std::string("malformed JSON: ") + e.what());
    }
    if (!j.is_object()) fail(source, "the top level must be a JSON object, not " + typeName(j));
    if (!j.contains("schema_version"))
        fail(source, "missing \"schema_version\" (this HeaveLab reads version " +
                         std::to_string(kSchemaVersion) + ")");
    const Json& ver = j["schema_version"];
    if (!ver.is_number_integer() || ver.get<long long>() != kSchemaVersion)
        fail(source, "unsupported schema_version " + ver.dump() + " (this HeaveLab reads version " +
                         std::to_string(kSchemaVersion) + ")");

    Scenario sc;
    for (const auto& [key, value] : j.items()) {
        if (key == "schema_version") continue;
        if (key == "id" || key == "title" || key == "description") {
            if (!value.is_string()) fail(source, "\"" + key + "\" must be a string");
            (key == "id" ? sc.id : key == "title" ? sc.title : sc.description) = value.get<std::string>();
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
            fail(source, "unknown top-level key \"" + key +
                             "\" (allowed: schema_version, id, title, description, model, heave, "
                             "solver, metrics, t_end)");
        if (!value.is_object()) fail(source, "\"" + key + "\" must be an object");
        for (const auto& [pk, pv] : value.items()) {
            const ParamSpec* s = findParam(pk);
            const std::string where = key + "." + pk;
            if (s == nullptr)
                fail(source, "unknown parameter \"" + where + "\" (heavelab-cli params lists them)");
            if (s->group != *sec)
                fail(source, "parameter \"" + where + "\" belongs in section \"" +
                                 std::string(groupName(s->group)) + "\"");
            readValue(sc.params, *s, pv, where, source);
        }
    }
    try {
        sc.params.validate();
    } catch (const std::invalid_argument& e) {
        fail(source, e.what());
    }
    return sc;
}

Scenario loadScenarioFile(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument(path.string() + ": cannot open the scenario file");
    std::ostringstream ss;
    ss << in.rdbuf();
    Scenario sc = parseScenario(ss.str(), path.string());
    if (sc.id.empty()) sc.id = path.stem().string();
    return sc;
}

std::string scenarioToJson(const Scenario& sc) {
    Json j;
    j["schema_version"] = kSchemaVersion;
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
    return j.dump(2) + "\n";
}

void saveScenarioFile(const Scenario& sc, const std::filesystem::path& path) {
    const std::string text = scenarioToJson(sc);
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error(path.string() + ": cannot write (" + tmp.string() + ")");
        out << text;
        out.flush();
        if (!out) throw std::runtime_error(path.string() + ": write failed");
    }
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) {
        std::filesystem::remove(tmp, ec);
        throw std::runtime_error(path.string() + ": cannot replace the file (" + ec.message() + ")");
    }
}

std::span<const Scenario> presets() {
    static const std::vector<Scenario> all = [] {
        std::vector<Scenario> v;
        for (const auto& [name, text] : detail::presetFiles()) {
            Scenario sc = parseScenario(text, "resources/scenarios/" + std::string(name));
            v.push_back(std::move(sc));
        }
        auto rank = [](const Scenario& s) {
            const auto it = std::find(kPresetOrder.begin(), kPresetOrder.end(), s.id);
            return static_cast<std::size_t>(it - kPresetOrder.begin());
        };
        std::stable_sort(v.begin(), v.end(),
                         [&](const Scenario& a, const Scenario& b) { return rank(a) < rank(b); });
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
    throw std::invalid_argument("unknown preset '" + std::string(id) + "' (available: " + ids + ")");
}

}  // namespace heavelab
