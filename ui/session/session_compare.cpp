// Side-by-side comparison of two sessions of one exercise (session_compare.h).
#include "ui/session/session_compare.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <map>
#include <stdexcept>

namespace heavelab::ui {
namespace {

using nlohmann::json;

constexpr std::string_view kReactionPrefix = "reaction: ";

struct ScoreParts {
    std::optional<double> score;
    std::vector<std::pair<std::string, std::optional<double>>> points, reactions;
};

std::optional<double> number(const json& o, const char* key) {
    const auto it = o.find(key);
    if (it == o.end() || !it->is_number()) return std::nullopt;
    return it->get<double>();
}

ScoreParts scoreParts(const SessionData& s) {
    ScoreParts p;
    if (s.scoreJson.empty()) return p;
    const json j = json::parse(s.scoreJson, nullptr, false);
    if (!j.is_object()) return p;
    p.score = number(j, "score");
    if (!j.contains("rules") || !j["rules"].is_array()) return p;
    for (const json& r : j["rules"]) {
        if (!r.is_object() || !r.contains("name") || !r["name"].is_string()) continue;
        const std::string name = r["name"].get<std::string>();
        if (name.starts_with(kReactionPrefix))
            p.reactions.emplace_back(name.substr(kReactionPrefix.size()), number(r, "value"));
        else
            p.points.emplace_back(name, number(r, "points"));
    }
    return p;
}

// The rows of A's order, then B's names A lacks.
using Named = std::vector<std::pair<std::string, std::optional<double>>>;
std::vector<CompareRow> sideBySide(const Named& a, const Named& b) {
    std::vector<CompareRow> rows;
    std::vector<bool> usedB(b.size(), false);
    for (const auto& [name, v] : a) {
        CompareRow row{name, v, std::nullopt};
        for (std::size_t i = 0; i < b.size(); ++i)
            if (!usedB[i] && b[i].first == name) {
                usedB[i] = true;
                row.b = b[i].second;
                break;
            }
        rows.push_back(std::move(row));
    }
    for (std::size_t i = 0; i < b.size(); ++i)
        if (!usedB[i]) rows.push_back({b[i].first, std::nullopt, b[i].second});
    return rows;
}

// Events named by their label; a repeated label gets its occurrence ("slack off (2)").
Named eventTimes(const SessionData& s) {
    Named out;
    std::map<std::string, int> seen;
    for (const ScenarioEvent& e : s.scenario.events) {
        const int n = ++seen[e.label];
        out.emplace_back(n == 1 ? e.label : e.label + " (" + std::to_string(n) + ")", e.t);
    }
    return out;
}

}  // namespace

SessionComparison compareSessions(const SessionData& a, const SessionData& b) {
    if (a.scenario.id != b.scenario.id)
        throw std::invalid_argument("the sessions are of different exercises (\"" + a.scenario.id + "\" and \"" +
                                    b.scenario.id + "\"): only sessions of one exercise compare");
    SessionComparison c;
    c.exercise = a.scenario.id;
    c.title = a.scenario.title.empty() ? a.scenario.id : a.scenario.title;
    c.whoA = {a.trainee, a.instructor};
    c.whoB = {b.trainee, b.instructor};
    const ScoreParts pa = scoreParts(a), pb = scoreParts(b);
    c.scoreA = pa.score;
    c.scoreB = pb.score;
    c.rules = sideBySide(pa.points, pb.points);
    c.reactions = sideBySide(pa.reactions, pb.reactions);
    c.events = sideBySide(eventTimes(a), eventTimes(b));
    return c;
}

}  // namespace heavelab::ui
