#include "operability_command.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>

#include "model/run/lanes.h"
#include "shard_options.h"
#include "model/study/operability.h"
#include "model/study/operable_fraction.h"
#include "model/study/scatter_diagram.h"
#include "model/study/study_file.h"
#include "operability_output.h"

namespace heavelab::cli {
namespace {

struct OperabilityOptions {
    ScenarioOptions source;
    std::string hs;
    std::string tp;
    long seeds = 1;
    std::string criterion = "bit_pp_kN<=10";
    long jobs = 0;  // 0 = all cores
    std::string shard = "1/1";
    std::optional<std::size_t> countShards;  // given: print the shard count for it, run nothing
    std::string outFile;
    bool quiet = false;
    std::string scatterFile;
    std::vector<std::string> with;
    double duration = 0;
    double minProbability = 0;
    bool json = false;
};

// Progress of the study on stderr: a redrawn count on a terminal, else a line per quarter.
// Called by the runner one case at a time (study::RunControl::progress).
class StudyProgress {
  public:
    StudyProgress(std::size_t total, bool quiet)
        : total_(total), quiet_(quiet), terminal_(stderrIsTerminal()) {}
    void caseDone(std::size_t done) {
        if (quiet_ || total_ == 0) return;
        if (terminal_) {
            std::fprintf(stderr, "\roperability: %zu/%zu cases", done, total_);
            if (done == total_) std::fputc('\n', stderr);
        } else {
            const std::size_t quarter = done * 4 / total_;
            if (quarter != lastQuarter_) {
                lastQuarter_ = quarter;
                std::fprintf(stderr, "operability: %zu/%zu cases\n", done, total_);
            }
        }
        std::fflush(stderr);
    }

  private:
    std::size_t total_, lastQuarter_ = 0;
    bool quiet_, terminal_;
};

// One lane's per-case CSV: the path itself for one lane, else "-A", "-B" before the extension.
std::string lanePath(const std::string& path, const std::string& letter, std::size_t lanes) {
    if (path.empty() || lanes == 1) return path;
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    const bool ext = dot != std::string::npos && (slash == std::string::npos || dot > slash + 1);
    return ext ? path.substr(0, dot) + "-" + letter + path.substr(dot) : path + "-" + letter;
}

// A sea of n_comp equally spaced frequencies repeats after 2 pi / d_omega: a longer sea state
// only repeats what the first period held.
void noteRepeatingSea(const Params& p) {
    const double period =
        2.0 * std::numbers::pi * p[P::n_comp] / (p[P::w_max] - p[P::w_min]);
    const double length = p[P::t_end] - p[P::t_win0];
    if (length <= period) return;
    std::cerr << "heavelab-cli: note: the JONSWAP sea (n_comp " << formatNumber(p[P::n_comp])
              << " on [" << formatNumber(p[P::w_min]) << ", " << formatNumber(p[P::w_max])
              << "] rad/s) repeats every " << formatNumber(std::round(period)) << " s, shorter than the "
              << formatNumber(length) << " s sea state; --set n_comp="
              << formatNumber(std::ceil(length * (p[P::w_max] - p[P::w_min]) / (2 * std::numbers::pi)))
              << " gives a sea that does not repeat\n";
}

void execute(const OperabilityOptions& o) {
    {  // no output may name an input (or another output): the files stay as they are
        const std::size_t n = 1 + o.with.size();
        std::vector<NamedPath> paths{{"--scenario", o.source.scenarioFile, false},
                                     {"--scatter", o.scatterFile, false}};
        for (const std::string& w : o.with) paths.push_back({"--with", w, false});
        for (std::size_t i = 0; i < n && !o.outFile.empty(); ++i)
            paths.push_back({"--out", lanePath(o.outFile, std::string(1, static_cast<char>('A' + i)), n), true});
        checkDistinctPaths(paths);
    }
    std::vector<OperabilityLane> lanes;
    lanes.push_back({"A", resolveScenario(o.source), {}, {}, {}});
    const Params a = lanes.front().scenario.params;
    for (std::size_t i = 0; i < o.with.size(); ++i) {
        if (i >= 25) throw CliError(ExitCode::kBadInput, "--with: at most 25 lanes besides A");
        Scenario sc = loadLaneScenario(o.with[i]);
        sc.params = onTheSeaOf(sc.params, a);  // lane A's sea, run length and metric window
        lanes.push_back({std::string(1, static_cast<char>('B' + i)), std::move(sc), {}, {}, {}});
    }
    std::optional<study::ScatterDiagram> scatter;
    study::Shard shard;
    try {
        if (!o.scatterFile.empty()) {
            if (!o.hs.empty() || !o.tp.empty())
                throw std::invalid_argument("--scatter takes the Hs and Tp of its diagram; "
                                            "give either --scatter or --hs and --tp");
            scatter = study::loadScatterDiagram(o.scatterFile);
        } else if (o.hs.empty() || o.tp.empty()) {
            throw std::invalid_argument("--hs and --tp are required (or --scatter FILE)");
        } else if (o.minProbability != 0) {
            throw std::invalid_argument("--min-probability needs --scatter");
        }
        study::OperabilityRequest rq{o.hs, o.tp, o.seeds, o.criterion};
        rq.scatter = scatter ? &*scatter : nullptr;
        rq.minProbability = o.minProbability;
        rq.duration = o.duration;
        for (auto& l : lanes) {
            try {
                l.study = study::makeOperabilityStudy(l.scenario.params, l.scenario.events, rq);
            } catch (const std::invalid_argument& e) {
                if (l.letter == "A") throw;
                throw std::invalid_argument("--with '" + o.with[static_cast<std::size_t>(l.letter[0] - 'B')] + "': " + e.what());
            }
        }
        if (o.jobs < 0 || o.jobs > 1024)
            throw std::invalid_argument("-j " + std::to_string(o.jobs) +
                                        ": must be in [0, 1024] (0 = all cores)");
        shard = study::parseShard(o.shard, "--shard");
    } catch (const std::invalid_argument& e) {
        throw CliError(ExitCode::kBadInput, e.what());
    }
    const std::size_t total = lanes.front().study.caseCount();
    if (o.countShards) {
        printShardCount(total, *o.countShards);
        return;
    }
    if (o.duration > 0) noteRepeatingSea(lanes.front().study.base);
    const study::CaseRange block = study::shardRange(total, shard);
    // the outputs are opened before the runs, so an unwritable path fails at once
    std::vector<std::unique_ptr<OutputFile>> outs;
    for (const auto& l : lanes) outs.push_back(openOutput(lanePath(o.outFile, l.letter, lanes.size())));

    StudyProgress progress(block.size() * lanes.size(), o.quiet);
    bool anySolverFailure = false, anyFailure = false;
    for (std::size_t li = 0; li < lanes.size(); ++li) {
        auto& l = lanes[li];
        study::RunControl control;
        control.jobs = static_cast<unsigned>(o.jobs);
        const std::size_t before = li * block.size();
        control.progress = [&](const study::Progress& p) { progress.caseDone(before + p.done); };
        const auto results = study::runOperability(l.study, control, block);
        auto& out = outs[li];
        if (out) out->stream() << study::operabilityCsvHeader(l.study, shard, block);
        for (const auto& r : results) {
            if (out) out->stream() << study::operabilityCsvRow(l.study, r);
            if (!r.result.ok()) {
                anyFailure = true;
                anySolverFailure = anySolverFailure || r.result.solverFailure;
                std::cerr << "heavelab-cli: lane " << l.letter << ", case " << r.c.index << " (Hs "
                          << formatNumber(r.c.hs) << " m, Tp " << formatNumber(r.c.tp)
                          << " s, seed " << r.c.seed << "): " << r.result.error << '\n';
            }
        }
        if (out) commitOutput(*out);
        l.cells = study::summariseCells(study::caseKpis(results, l.study.criterion), l.study.criterion);
        l.fraction = study::operableFraction(l.study, l.cells);
    }

    std::string shardNote;
    if (shard.count > 1)
        shardNote = ", shard " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
                    " (cases [" + std::to_string(block.begin) + ", " + std::to_string(block.end) +
                    ") of " + std::to_string(total) + ")";
    if (o.json)
        printOperabilityJson(std::cout, lanes, scatter ? &*scatter : nullptr);
    else
        printOperabilityText(std::cout, lanes, scatter ? &*scatter : nullptr, shardNote);
    std::cout << std::flush;
    if (!std::cout) throw CliError(ExitCode::kIo, "cannot write the summary to stdout");
    if (anyFailure)
        throw CliError(anySolverFailure ? ExitCode::kSolver : ExitCode::kBadInput,
                       "some cases failed (listed above); their rows carry the error");
}

}  // namespace

Command addOperabilityCommand(CLI::App& app) {
    auto opts = std::make_shared<OperabilityOptions>();
    auto* sub = app.add_subcommand(
        "operability",
        "JONSWAP runs for every (Hs, Tp, seed): per-case CSV and per-cell KPI mean, worst and "
        "pass/fail");
    addScenarioOptions(*sub, opts->source, true);
    sub->add_option("--hs", opts->hs,
                    "Significant heave values, m: a:b:n or v1,v2,... (required without --scatter)")
        ->type_name("A:B:N");
    sub->add_option("--tp", opts->tp, "Peak periods, s: a:b:n or v1,v2,... (required without --scatter)")
        ->type_name("A:B:N");
    sub->add_option("--scatter", opts->scatterFile,
                    "Scatter diagram CSV (Hs rows, Tp or Tz columns, occurrences): its cells with "
                    "p > 0 run, and each lane's operable fraction sum p x pass is printed")
        ->type_name("FILE");
    sub->add_option("--with", opts->with,
                    "Another lane (preset id or scenario file) on lane A's sea, run length and "
                    "metric window; repeatable")
        ->type_name("ID|FILE");
    sub->add_option("--duration", opts->duration,
                    "Length of each sea state, s: t_end = t_win0 + S (default: the scenario's "
                    "metric window; 10800 for 3-hour sea states)")
        ->type_name("S");
    sub->add_option("--min-probability", opts->minProbability,
                    "Cells with p below P are not run; the fraction is then a bound [lo, hi] "
                    "(default 0: every cell with p > 0 runs)")
        ->type_name("P");
    sub->add_option("--seeds", opts->seeds,
                    "Seeds per cell: s_j = the scenario's seed + j, j = 0..N-1 (default 1)")
        ->type_name("N");
    sub->add_option("--criterion", opts->criterion,
                    "Pass criterion on a metric, KPI<=VALUE or KPI>=VALUE, applied to "
                    "the worst seed (default bit_pp_kN<=10)")
        ->type_name("KPI<=VALUE");
    sub->add_option("-j,--jobs", opts->jobs, "Worker threads (default 0 = all cores)")
        ->type_name("N");
    sub->add_option("--shard", opts->shard,
                    "Run only block i of N contiguous blocks of the case list (default 1/1)")
        ->type_name("I/N");
    addCountShardsOption(*sub, opts->countShards);
    sub->add_option("--out", opts->outFile,
                    "Per-case CSV (study header, one row per case); with --with one file per "
                    "lane, -A, -B before the extension")
        ->type_name("FILE");
    sub->add_flag("-q,--quiet", opts->quiet, "No progress on stderr");
    sub->add_flag("--json", opts->json,
                  "Standard output is one JSON object: the scatter diagram, criterion and per "
                  "lane its operable fraction and cells");
    sub->footer(
        "Cases: Hs outer, Tp, seed inner; heave_type is set to jonswap. Seed j = 0 is the "
        "scenario's own sea, so --preset J1 --hs 1.2 --tp 10 reproduces `run --preset J1`.\n"
        "Example: heavelab-cli operability --preset J1 --hs 0.5:2.5:5 --tp 6:14:5 --seeds 3 "
        "--t-end 120 --out op.csv\n"
        "Scatter: heavelab-cli operability --preset A3 --with I1 --scatter "
        "northern-north-sea.csv --seeds 3 --duration 10800");
    return {sub, [opts] { execute(*opts); }};
}

}  // namespace heavelab::cli
