#include "operability_command.h"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include "model/metrics.h"
#include "model/simulation.h"
#include "operability_study.h"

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
    std::string outFile;
    bool quiet = false;
};

struct CaseResult {
    MetricList metrics;
    std::string error;  // empty = ok
    bool solverFailure = false;
};

CaseResult runCase(const Params& p) {
    CaseResult r;
    try {
        Simulation sim(p);
        MetricsRecorder recorder(p);
        sim.advanceTo(p[P::t_end], recorder);
        r.metrics = recorder.metrics();
    } catch (const SimulationError& e) {
        r.error = "simulation failed at t = " + formatNumber(e.time()) + " s: " + e.what();
        r.solverFailure = true;
    } catch (const std::exception& e) {
        r.error = e.what();
    }
    return r;
}

// Progress of the study on stderr: a redrawn count on a terminal, else a line per quarter.
class StudyProgress {
  public:
    StudyProgress(std::size_t total, bool quiet)
        : total_(total), quiet_(quiet), terminal_(stderrIsTerminal()) {}
    void caseDone() {
        if (quiet_ || total_ == 0) return;
        std::lock_guard lock(mutex_);
        ++done_;
        if (terminal_) {
            std::fprintf(stderr, "\roperability: %zu/%zu cases", done_, total_);
            if (done_ == total_) std::fputc('\n', stderr);
        } else {
            const std::size_t quarter = done_ * 4 / total_;
            if (quarter != lastQuarter_) {
                lastQuarter_ = quarter;
                std::fprintf(stderr, "operability: %zu/%zu cases\n", done_, total_);
            }
        }
        std::fflush(stderr);
    }

  private:
    std::size_t total_, done_ = 0, lastQuarter_ = 0;
    bool quiet_, terminal_;
    std::mutex mutex_;
};

std::string rowText(const StudyCase& c, const CaseResult& r,
                    const std::vector<std::string>& columns) {
    std::string row = std::to_string(c.index) + "," + formatNumber(c.hs) + "," +
                      formatNumber(c.tp) + "," + std::to_string(c.seed);
    for (const auto& name : columns) {
        row += ",";
        for (const auto& [n, v] : r.metrics)
            if (n == name) row += formatNumber(v);
    }
    row += "," + csvField(r.error) + "\n";
    return row;
}

void execute(const OperabilityOptions& o) {
    Scenario sc = resolveScenario(o.source);
    Study study;
    study.base = sc.params;
    study.base.set(P::heave_type, static_cast<double>(HeaveType::kJonswap));
    study.hs = parseStudyAxis(o.hs, "--hs", paramSpec(P::Hs));
    study.tp = parseStudyAxis(o.tp, "--tp", paramSpec(P::Tp));
    if (o.seeds < 1 || o.seeds > 1000000)
        throw CliError(ExitCode::kBadInput,
                       "--seeds " + std::to_string(o.seeds) + ": must be in [1, 1000000]");
    study.seeds = o.seeds;
    const double lastSeed = study.base[P::seed] + static_cast<double>(o.seeds - 1);
    if (lastSeed > paramSpec(P::seed).max)
        throw CliError(ExitCode::kBadInput, "--seeds " + std::to_string(o.seeds) +
                                                ": seed + N - 1 exceeds the largest seed " +
                                                formatNumber(paramSpec(P::seed).max));
    study.criterion = parseCriterion(o.criterion, study.metricColumns());
    if (o.jobs < 0 || o.jobs > 1024)
        throw CliError(ExitCode::kBadInput,
                       "-j " + std::to_string(o.jobs) + ": must be in [0, 1024] (0 = all cores)");
    const StudyShard shard = parseStudyShard(o.shard);
    const std::size_t total = study.caseCount();
    if (total > 100000000)
        throw CliError(ExitCode::kBadInput, "--hs x --tp x --seeds gives " + std::to_string(total) +
                                                " cases; at most 100000000");
    // every parameter set is checked before any case runs; the static balance does not depend
    // on the sea, so one probe Simulation checks it for all
    try {
        for (double hs : study.hs)
            for (double tp : study.tp) study.paramsFor({0, hs, tp, study.baseSeed()}).validate();
        Simulation probe(study.paramsFor(study.at(0)));
    } catch (const std::invalid_argument& e) {
        throw CliError(ExitCode::kBadInput, e.what());
    }
    const CaseBlock block = shardBlock(total, shard);
    // the output is opened before the runs, so an unwritable path fails at once
    std::unique_ptr<OutputFile> out = openOutput(o.outFile);

    const std::size_t n = block.end - block.begin;
    std::vector<CaseResult> results(n);
    StudyProgress progress(n, o.quiet);
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const std::size_t threads =
        std::min<std::size_t>(o.jobs == 0 ? cores : static_cast<std::size_t>(o.jobs), n);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i = next++; i < n; i = next++) {
            results[i] = runCase(study.paramsFor(study.at(block.begin + i)));
            progress.caseDone();
        }
    };
    std::vector<std::thread> workers;
    for (std::size_t w = 1; w < threads; ++w) workers.emplace_back(work);
    work();
    for (auto& t : workers) t.join();

    const auto columns = study.metricColumns();
    std::vector<CaseKpi> kpis;
    bool anySolverFailure = false, anyFailure = false;
    if (out) out->stream() << studyCsvHeader(study, shard, block);
    for (std::size_t i = 0; i < n; ++i) {
        const StudyCase c = study.at(block.begin + i);
        const CaseResult& r = results[i];
        if (out) out->stream() << rowText(c, r, columns);
        CaseKpi k{formatNumber(c.hs), formatNumber(c.tp), std::nullopt};
        if (r.error.empty()) {
            k.kpi = metricValue(r.metrics, study.criterion.kpi);
        } else {
            anyFailure = true;
            anySolverFailure = anySolverFailure || r.solverFailure;
            std::cerr << "heavelab-cli: case " << c.index << " (Hs " << k.hs << " m, Tp " << k.tp
                      << " s, seed " << c.seed << "): " << r.error << '\n';
        }
        kpis.push_back(std::move(k));
    }
    if (out) commitOutput(*out);

    std::cout << "Operability of " << sc.id << " (JONSWAP, gamma "
              << formatNumber(study.base[P::gamma]) << ", seeds " << study.baseSeed() << ".."
              << study.baseSeed() + static_cast<std::uint64_t>(study.seeds - 1) << ", t_end "
              << formatNumber(study.base[P::t_end]) << " s), study " << study.id();
    if (shard.count > 1)
        std::cout << ", shard " << shard.index << "/" << shard.count << " (cases [" << block.begin
                  << ", " << block.end << ") of " << total << ")";
    std::cout << ":\n";
    printCellSummary(std::cout, kpis, study.criterion);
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
                    "Pass criterion on a spec 12.3 metric, KPI<=VALUE or KPI>=VALUE, applied to "
                    "the worst seed (default bit_pp_kN<=10)")
        ->type_name("KPI<=VALUE");
    sub->add_option("-j,--jobs", opts->jobs, "Worker threads (default 0 = all cores)")
        ->type_name("N");
    sub->add_option("--shard", opts->shard,
                    "Run only block i of N contiguous blocks of the case list (default 1/1)")
        ->type_name("I/N");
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
