#include "operability_output.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "cell_table.h"
#include "cli_common.h"

namespace heavelab::cli {
namespace {

using Json = nlohmann::ordered_json;

std::string fixed4(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4f", v);
    return buf;
}

std::string days(double v, bool sign = false) {
    char buf[32];
    std::snprintf(buf, sizeof buf, sign ? "%+.1f" : "%.1f", v * study::kDaysPerYear);
    return buf;
}

std::string g6(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

Json optional(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

}  // namespace

std::string fractionText(const study::OperableFraction& f) {
    if (f.exact()) return fixed4(f.fraction) + " (" + days(f.fraction) + " days a year)";
    return "between " + fixed4(f.fraction) + " and " + fixed4(f.upper()) + " (" +
           days(f.fraction) + " to " + days(f.upper()) + " days a year)";
}

void printOperabilityText(std::ostream& out, const std::vector<OperabilityLane>& lanes,
                          const study::ScatterDiagram* scatter, const std::string& shardNote) {
    if (scatter != nullptr) {
        out << "Scatter diagram " << scatter->name << ": " << scatter->hs.size() << " Hs x "
            << scatter->periods.size() << " " << scatter->periodName() << " bins";
        if (scatter->normalised())
            out << ", occurrences sum to " << g6(scatter->total) << " (normalised: p = occurrence / sum)";
        if (scatter->period == study::ScatterPeriod::kTz)
            out << ", Tz run as the JONSWAP Tp of gamma " << formatNumber(lanes[0].study.base[P::gamma]);
        out << "\n";
    }
    for (const auto& l : lanes) {
        const auto& st = l.study;
        out << "Lane " << l.letter << ": operability of " << l.scenario.id << " (JONSWAP, gamma "
            << formatNumber(st.base[P::gamma]) << ", seeds " << st.baseSeed() << ".."
            << st.baseSeed() + static_cast<std::uint64_t>(st.seeds - 1) << ", sea state of "
            << formatNumber(st.base[P::t_end] - st.base[P::t_win0]) << " s after "
            << formatNumber(st.base[P::t_win0]) << " s), study " << st.id() << shardNote << ":\n";
        printCellSummary(out, l.cells, st.criterion, st.fromScatter() ? &st : nullptr);
        if (!st.fromScatter()) continue;
        out << "Operable fraction of " << l.letter << " (" << l.scenario.id
            << "): " << fractionText(l.fraction) << "\n";
        if (l.fraction.notRun > 0)
            out << "  " << l.fraction.cellsNotRun << " cells with p < "
                << formatNumber(st.minProbability) << " not run (p = " << fixed4(l.fraction.notRun)
                << "), counted as neither pass nor fail\n";
        if (l.fraction.undecided > 0)
            out << "  cells not finished (p = " << fixed4(l.fraction.undecided)
                << ") counted as neither pass nor fail\n";
    }
    if (scatter == nullptr) return;
    for (std::size_t i = 1; i < lanes.size(); ++i) {
        const auto& a = lanes[0].fraction;
        const auto& b = lanes[i].fraction;
        out << lanes[i].letter << " (" << lanes[i].scenario.id << ") against A ("
            << lanes[0].scenario.id << "): " << days(b.fraction - a.fraction, true);
        if (!a.exact() || !b.exact())
            out << " (bounds " << days(b.fraction - a.upper(), true) << " to "
                << days(b.upper() - a.fraction, true) << ")";
        out << " days a year\n";
    }
}

void printOperabilityJson(std::ostream& out, const std::vector<OperabilityLane>& lanes,
                          const study::ScatterDiagram* scatter) {
    Json j;
    const auto& first = lanes.front().study;
    if (scatter != nullptr)
        j["scatter"] = {{"file", scatter->name},
                        {"period", scatter->periodName()},
                        {"occurrence_sum", scatter->total},
                        {"normalised", scatter->normalised()},
                        {"min_probability", first.minProbability}};
    j["criterion"] = first.criterion.text();
    j["seeds"] = first.seeds;
    j["duration_s"] = first.base[P::t_end] - first.base[P::t_win0];
    Json arr = Json::array();
    for (const auto& l : lanes) {
        const auto& st = l.study;
        Json lane{{"lane", l.letter}, {"id", l.scenario.id}, {"study", st.id()}};
        if (st.fromScatter()) {
            lane["operable_fraction"] = l.fraction.fraction;
            lane["operable_fraction_upper"] = l.fraction.upper();
            lane["probability_not_run"] = l.fraction.notRun;
            lane["days_per_year"] = l.fraction.fraction * study::kDaysPerYear;
        }
        Json cells = Json::array();
        for (const auto& c : l.cells) {
            Json cell{{"hs", c.hs}, {"tp", c.tp}};
            if (!st.tz.empty())
                for (std::size_t k = 0; k < st.tp.size(); ++k)
                    if (st.tp[k] == c.tp) cell["tz"] = st.tz[k];
            if (st.fromScatter()) cell["probability"] = st.cellProbability(c.hs, c.tp);
            cell["pass"] = c.pass;
            cell["seeds"] = c.seeds;
            cell["passing_seeds"] = c.passingSeeds;
            cell["failed_runs"] = c.failedRuns;
            cell["mean"] = optional(c.mean);
            cell["worst"] = optional(c.worst);
            cell["spread"] = optional(c.spread);
            cell["margin"] = optional(c.margin);
            cells.push_back(std::move(cell));
        }
        lane["cells"] = std::move(cells);
        arr.push_back(std::move(lane));
    }
    j["lanes"] = std::move(arr);
    out << j.dump(2) << '\n';
}

}  // namespace heavelab::cli
