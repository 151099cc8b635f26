// Vessel heave RAO tables (vessel_rao.h): reading, sorting, phase unwrapping and interpolation.
#include "model/physics/vessel_rao.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <utility>

#include "model/physics/numeric_csv.h"
#include "model/util/text_limits.h"

namespace heavelab {
namespace detail {
// resources/vessels/*.csv, embedded at build time (embed_scenarios.cmake)
const std::vector<std::pair<std::string_view, std::string_view>>& vesselFiles();
}  // namespace detail

namespace {

[[noreturn]] void failAt(const std::string& source, int line, const std::string& what) {
    throw std::invalid_argument(shortenForMessage(source) + ": line " + std::to_string(line) +
                                ": " + what);
}

}  // namespace

VesselRao parseVesselRao(std::string_view text, const std::string& source) {
    const NumericCsv csv = parseNumericCsv(text, source);
    const std::vector<std::string>& h = csv.header;
    const bool period = !h.empty() && h[0] == "period_s";
    const bool hz = !h.empty() && h[0] == "frequency_hz";
    const bool rads = !h.empty() && h[0] == "frequency_rad_s";
    if (h.size() != 3 || !(period || hz || rads) || h[1] != "amplitude_m_per_m" ||
        h[2] != "phase_deg")
        throw std::invalid_argument(
            shortenForMessage(source) +
            ": the header must be period_s (or frequency_hz, frequency_rad_s),amplitude_m_per_m,"
            "phase_deg");
    if (csv.rows.size() < 3)
        throw std::invalid_argument(shortenForMessage(source) + ": " +
                                    std::to_string(csv.rows.size()) +
                                    " rows; a RAO table needs at least 3");
    struct Row {
        double omega, amp, phase;
        int line;
    };
    std::vector<Row> rows;
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
        const auto& r = csv.rows[i];
        const int line = csv.lines[i];
        if (r[0] <= 0.0) failAt(source, line, h[0] + " must be greater than 0");
        if (r[1] < 0.0) failAt(source, line, "amplitude_m_per_m must not be negative");
        const double w = period ? 2.0 * std::numbers::pi / r[0]
                         : hz   ? 2.0 * std::numbers::pi * r[0]
                                : r[0];
        rows.push_back({w, r[1], r[2] * std::numbers::pi / 180.0, line});
    }
    std::stable_sort(rows.begin(), rows.end(),
                     [](const Row& a, const Row& b) { return a.omega < b.omega; });
    VesselRao rao;
    for (std::size_t i = 0; i < rows.size(); ++i) {
        if (i > 0 && !(rows[i].omega > rows[i - 1].omega))
            failAt(source, rows[i].line,
                   h[0] + " repeats the one of line " + std::to_string(rows[i - 1].line));
        double ph = rows[i].phase;
        // unwrap: the branch closest to the previous row's phase
        if (i > 0) ph -= 2.0 * std::numbers::pi *
                         std::round((ph - rao.phase.back()) / (2.0 * std::numbers::pi));
        rao.omega.push_back(rows[i].omega);
        rao.amp.push_back(rows[i].amp);
        rao.phase.push_back(ph);
    }
    return rao;
}

VesselRao loadVesselRao(const std::filesystem::path& path) {
    return parseVesselRao(readBoundedFile(path, kMaxRaoFileBytes, "vessel RAO file"),
                          path.string());
}

const VesselRao& builtInVessel(std::string_view name) {
    static const std::map<std::string, VesselRao, std::less<>> tables = [] {
        std::map<std::string, VesselRao, std::less<>> m;
        for (const auto& [file, text] : detail::vesselFiles()) {
            std::string stem(file.substr(0, file.rfind('.')));
            m.emplace(stem, parseVesselRao(text, "resources/vessels/" + std::string(file)));
        }
        return m;
    }();
    const auto it = tables.find(name);
    if (it == tables.end())
        throw std::invalid_argument("no built-in vessel '" +
                                    shortenForMessage(name, kMessageFieldChars) + "'");
    return it->second;
}

RaoValue raoAt(const VesselRao& rao, double omega) {
    const auto& w = rao.omega;
    if (omega <= w.front()) return {rao.amp.front(), rao.phase.front()};
    if (omega >= w.back()) return {rao.amp.back(), rao.phase.back()};
    const auto hi = static_cast<std::size_t>(std::upper_bound(w.begin(), w.end(), omega) - w.begin());
    const std::size_t lo = hi - 1;
    const double s = (omega - w[lo]) / (w[hi] - w[lo]);
    return {rao.amp[lo] + (rao.amp[hi] - rao.amp[lo]) * s,
            rao.phase[lo] + (rao.phase[hi] - rao.phase[lo]) * s};
}

}  // namespace heavelab
