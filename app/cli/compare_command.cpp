#include "compare_command.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include <nlohmann/json.hpp>

#include "model/run/lanes.h"
#include "model/analysis/metrics.h"
#include "model/run/simulation.h"
#include "text_table.h"

namespace heavelab::cli {
namespace {

using Json = nlohmann::ordered_json;

struct CompareOptions {
    ScenarioOptions source;
    std::vector<std::string> with;
    bool json = false;
};

struct Lane {
    std::string letter;  // "A", "B", ...
    Scenario scenario;
    MetricList metrics;
    std::string error;  // empty = ok
    bool solverFailure = false;
};

std::string seaText(const Params& p) {
    if (p.heaveType() == HeaveType::kJonswap)
        return "JONSWAP Hs " + formatNumber(p[P::Hs]) + " m, Tp " + formatNumber(p[P::Tp]) +
               " s, gamma " + formatNumber(p[P::gamma]) + ", seed " + formatNumber(p[P::seed]);
    return "regular, heave_amp " + formatNumber(p[P::heave_amp]) + " m, heave_T " +
           formatNumber(p[P::heave_T]) + " s";
}

void runLane(Lane& lane, const std::vector<ScenarioEvent>& events) {
    try {
        const Params& p = lane.scenario.params;
        Simulation sim(p);
        if (!events.empty()) sim.setEventSchedule(EventSchedule(events));
        MetricsRecorder recorder(p);
        sim.advanceTo(p[P::t_end], recorder);
        lane.metrics = recorder.metrics();
    } catch (const SimulationError& e) {
        lane.error = "simulation failed at t = " + formatNumber(e.time()) + " s: " + e.what();
        lane.solverFailure = true;
    } catch (const std::exception& e) {
        lane.error = e.what();
    }
}

std::optional<double> find(const MetricList& m, const std::string& name) {
    for (const auto& [n, v] : m)
        if (n == name) return v;
    return std::nullopt;
}

std::string cell(std::optional<double> v) {
    if (!v) return "-";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6g", *v);
    return buf;
}

void execute(const CompareOptions& o) {
    std::vector<Lane> lanes;
    lanes.push_back({"A", resolveScenario(o.source), {}, {}, false});
    // a copy: lanes.push_back below may reallocate and leave a reference to lane A dangling
    const Params a = lanes.front().scenario.params;
    // lane A's timed events (checked by resolveScenario) apply to every lane, as in the window
    const std::vector<ScenarioEvent> events = lanes.front().scenario.events;
    for (std::size_t i = 0; i < o.with.size(); ++i) {
        if (i >= 25) throw CliError(ExitCode::kBadInput, "--with: at most 25 lanes besides A");
        Lane lane{std::string(1, static_cast<char>('B' + i)), loadLaneScenario(o.with[i]), {}, {}, false};
        Params& p = lane.scenario.params;
        std::string differing;
        for (const auto& s : paramTable())
            if (sharedWithLaneA(s) && s.group == ParamGroup::kHeave && p[s.id] != a[s.id])
                differing += (differing.empty() ? "" : ", ") + std::string(s.key);
        p = onTheSeaOf(p, a);  // the sea, run length, metric window and output grid of lane A
        if (!differing.empty())
            std::cerr << "heavelab-cli: note: lane " << lane.letter << " (" << lane.scenario.id
                      << ") runs on lane A's sea; its own heave settings (" << differing
                      << ") are not used\n";
        try {
            p.validate();
            validateEvents(p, events);
            Simulation probe(p);  // balance and validation errors before any lane runs
        } catch (const std::invalid_argument& e) {
            throw CliError(ExitCode::kBadInput, "--with '" + o.with[i] + "': " + e.what());
        }
        lanes.push_back(std::move(lane));
    }
    try {
        Simulation probe(a);
    } catch (const std::invalid_argument& e) {
        throw CliError(ExitCode::kBadInput, e.what());
    }

    // independent Simulations, one thread each, at most as many at once as there are cores
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    std::atomic<std::size_t> next{0};
    std::vector<std::thread> workers;
    for (unsigned w = 0; w < std::min<std::size_t>(cores, lanes.size()); ++w)
        workers.emplace_back([&] {
            for (std::size_t i = next++; i < lanes.size(); i = next++) runLane(lanes[i], events);
        });
    for (auto& t : workers) t.join();
    for (const auto& l : lanes)
        if (!l.error.empty())
            throw CliError(l.solverFailure ? ExitCode::kSolver : ExitCode::kBadInput,
                           "lane " + l.letter + " (" + l.scenario.id + "): " + l.error);

    const bool anySub = std::any_of(lanes.begin(), lanes.end(), [](const Lane& l) {
        return l.scenario.params.flag(P::sub_on);
    });
    const std::vector<std::string> names = metricNames(anySub);
    const Lane& ref = lanes.front();
    if (o.json) {
        Json j;
        Json sea = Json::object();
        for (const auto& s : paramTable())
            if (s.group == ParamGroup::kHeave) {
                if (s.kind == ParamKind::kChoice)
                    sea[std::string(s.key)] =
                        std::string(paramChoices(s.id)[static_cast<std::size_t>(a[s.id])]);
                else
                    sea[std::string(s.key)] = a[s.id];
            }
        j["sea"] = sea;
        j["t_end"] = a[P::t_end];
        j["t_win0"] = a[P::t_win0];
        Json arr = Json::array();
        for (const auto& l : lanes) {
            Json m = Json::object();
            for (const auto& [n, v] : l.metrics) m[n] = v;
            arr.push_back({{"lane", l.letter},
                           {"id", l.scenario.id},
                           {"title", l.scenario.title},
                           {"metrics", m}});
        }
        j["lanes"] = arr;
        Json diffs = Json::array();
        for (std::size_t i = 1; i < lanes.size(); ++i) {
            Json m = Json::object();
            for (const auto& [n, v] : lanes[i].metrics)
                if (const auto r = find(ref.metrics, n)) m[n] = v - *r;
            diffs.push_back({{"lane", lanes[i].letter},
                             {"id", lanes[i].scenario.id},
                             {"vs", ref.scenario.id},
                             {"metrics", m}});
        }
        j["differences"] = diffs;
        std::cout << j.dump(2) << '\n' << std::flush;
    } else {
        const MetricWindow w = metricWindow(a);
        std::cout << "Lanes on " << ref.scenario.id << "'s sea (" << seaText(a) << "), t_end "
                  << formatNumber(a[P::t_end]) << " s, metric window ["
                  << formatNumber(static_cast<double>(w.k0) * a[P::dt_out]) << ", "
                  << formatNumber(static_cast<double>(w.k1) * a[P::dt_out]) << ") s:";
        for (const auto& l : lanes) std::cout << "  " << l.letter << " = " << l.scenario.id;
        std::cout << '\n';
        std::vector<std::string> header{"metric", ref.scenario.id};
        for (std::size_t i = 1; i < lanes.size(); ++i) {
            header.push_back(lanes[i].scenario.id);
            header.push_back(lanes[i].letter + " - A");
        }
        TextTable t(header);
        for (const auto& n : names) {
            const auto r = find(ref.metrics, n);
            std::vector<std::string> row{n, cell(r)};
            for (std::size_t i = 1; i < lanes.size(); ++i) {
                const auto v = find(lanes[i].metrics, n);
                row.push_back(cell(v));
                row.push_back(v && r ? cell(*v - *r) : "-");
            }
            t.addRow(std::move(row));
        }
        t.print(std::cout);
        std::cout << std::flush;
    }
    if (!std::cout) throw CliError(ExitCode::kIo, "cannot write the comparison to stdout");
}

}  // namespace

Command addCompareCommand(CLI::App& app) {
    auto opts = std::make_shared<CompareOptions>();
    auto* sub = app.add_subcommand(
        "compare",
        "Run lanes side by side on lane A's sea; each lane's metrics and "
        "the differences against A");
    addScenarioOptions(*sub, opts->source, true);
    sub->add_option("--with", opts->with,
                    "Another lane: preset id or scenario file (repeatable); runs on lane A's sea, "
                    "t_end and metric window")
        ->required()
        ->take_all()
        ->type_name("ID|FILE");
    sub->add_flag("--json", opts->json, "Machine-readable output");
    sub->footer(
        "--set and --t-end apply to lane A; every lane takes A's heave section, t_end, "
        "t_win0 and f_hf, and runs lane A's timed events.\nExample: heavelab-cli compare --preset A3 --with I1 --with L1 "
        "--t-end 120");
    return {sub, [opts] { execute(*opts); }};
}

}  // namespace heavelab::cli
