// The scenario library (scenario.h): the presets, exercises and exercise answers compiled in
// from resources/ (heavelab_preset_data), parsed once on first use and looked up by id.
#include "model/io/scenario.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

#include "model/util/text_limits.h"

namespace heavelab {
namespace detail {
const std::vector<std::pair<std::string_view, std::string_view>>& presetFiles();
const std::vector<std::pair<std::string_view, std::string_view>>& exerciseFiles();
const std::vector<std::pair<std::string_view, std::string_view>>& exerciseAnswerFiles();
}  // namespace detail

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
