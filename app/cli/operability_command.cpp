#include "operability_command.h"

#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include "cell_table.h"
#include "shard_options.h"
#include "model/study/operability.h"
#include "model/study/study_file.h"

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

void execute(const OperabilityOptions& o) {
    checkDistinctPaths({{"--scenario", o.source.scenarioFile, false}, {"--out", o.outFile, true}});
    Scenario sc = resolveScenario(o.source);
    study::OperabilityStudy st;
    study::Shard shard;
    try {
        st = study::makeOperabilityStudy(sc.params, sc.events, {o.hs, o.tp, o.seeds, o.criterion});
        if (o.jobs < 0 || o.jobs > 1024)
            throw std::invalid_argument("-j " + std::to_string(o.jobs) +
                                        ": must be in [0, 1024] (0 = all cores)");
        shard = study::parseShard(o.shard, "--shard");
    } catch (const std::invalid_argument& e) {
        throw CliError(ExitCode::kBadInput, e.what());
    }
    const std::size_t total = st.caseCount();
    if (o.countShards) {
        printShardCount(total, *o.countShards);
        return;
    }
    const study::CaseRange block = study::shardRange(total, shard);
    // the output is opened before the runs, so an unwritable path fails at once
    std::unique_ptr<OutputFile> out = openOutput(o.outFile);

    StudyProgress progress(block.size(), o.quiet);
    study::RunControl control;
    control.jobs = static_cast<unsigned>(o.jobs);
    control.progress = [&](const study::Progress& p) { progress.caseDone(p.done); };
    const auto results = study::runOperability(st, control, block);

    bool anySolverFailure = false, anyFailure = false;
    if (out) out->stream() << study::operabilityCsvHeader(st, shard, block);
    for (const auto& r : results) {
        if (out) out->stream() << study::operabilityCsvRow(st, r);
        if (!r.result.ok()) {
            anyFailure = true;
            anySolverFailure = anySolverFailure || r.result.solverFailure;
            std::cerr << "heavelab-cli: case " << r.c.index << " (Hs " << formatNumber(r.c.hs)
                      << " m, Tp " << formatNumber(r.c.tp) << " s, seed " << r.c.seed
                      << "): " << r.result.error << '\n';
        }
    }
    if (out) commitOutput(*out);

    std::cout << "Operability of " << sc.id << " (JONSWAP, gamma "
              << formatNumber(st.base[P::gamma]) << ", seeds " << st.baseSeed() << ".."
              << st.baseSeed() + static_cast<std::uint64_t>(st.seeds - 1) << ", t_end "
              << formatNumber(st.base[P::t_end]) << " s), study " << st.id();
    if (shard.count > 1)
        std::cout << ", shard " << shard.index << "/" << shard.count << " (cases [" << block.begin
                  << ", " << block.end << ") of " << total << ")";
    std::cout << ":\n";
    printCellSummary(std::cout,
                     study::summariseCells(study::caseKpis(results, st.criterion), st.criterion),
                     st.criterion);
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
    sub->add_option("--hs", opts->hs, "Significant heave values, m: a:b:n or v1,v2,...")
        ->required()
        ->type_name("A:B:N");
    sub->add_option("--tp", opts->tp, "Peak periods, s: a:b:n or v1,v2,...")
        ->required()
        ->type_name("A:B:N");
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
    sub->add_option("--out", opts->outFile, "Per-case CSV (study header, one row per case)")
        ->type_name("FILE");
    sub->add_flag("-q,--quiet", opts->quiet, "No progress on stderr");
    sub->footer(
        "Cases: Hs outer, Tp, seed inner; heave_type is set to jonswap. Seed j = 0 is the "
        "scenario's own sea, so --preset J1 --hs 1.2 --tp 10 reproduces `run --preset J1`.\n"
        "Example: heavelab-cli operability --preset J1 --hs 0.5:2.5:5 --tp 6:14:5 --seeds 3 "
        "--t-end 120 --out op.csv");
    return {sub, [opts] { execute(*opts); }};
}

}  // namespace heavelab::cli
