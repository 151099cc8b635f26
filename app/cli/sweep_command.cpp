#include "sweep_command.h"

#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>

#include "model/util/output_file.h"
#include "model/study/study_file.h"
#include "model/study/sweep.h"
#include "model/util/text_limits.h"
#include "shard_options.h"

namespace heavelab::cli {
namespace {

struct SweepOptions {
    ScenarioOptions source;
    std::vector<std::string> params;
    unsigned jobs = 0;                 // 0 = all cores
    std::optional<std::string> shard;  // given: the output carries the study identity
    std::optional<std::size_t> countShards;  // given: print the shard count for it, run nothing
    std::string outFile;
    bool header = false;
    bool quiet = false;
};

using Clock = std::chrono::steady_clock;

void execute(const SweepOptions& o) {
    checkDistinctPaths({{"--scenario", o.source.scenarioFile, false}, {"--out", o.outFile, true}});
    const Scenario sc = resolveScenario(o.source);
    study::Sweep sweep;
    study::Shard shard;
    std::size_t total = 0;
    try {
        sweep = study::makeSweep(sc.params, sc.events, o.params, "--param");
        if (o.shard) shard = study::parseShard(*o.shard, "--shard");
        total = sweep.caseCount();
    } catch (const std::invalid_argument& e) {
        throw CliError(ExitCode::kBadInput, e.what());
    }
    if (o.countShards) {
        printShardCount(total, *o.countShards);
        return;
    }
    const study::CaseRange range = study::shardRange(total, shard);
    const std::size_t count = range.size();

    std::unique_ptr<OutputFile> file;
    try {
        file = std::make_unique<OutputFile>(o.outFile.empty() ? "-" : o.outFile);
    } catch (const OutputError& e) {
        throw CliError(ExitCode::kIo, e.what());
    }
    std::ostream& out = file->stream();
    // a shard says which study and which block it holds, so `merge` can check and join them;
    // without --shard the table is the plain CSV, no identity lines
    if (o.shard) out << study::sweepIdentityHeader(sweep, shard, range);
    out << study::sweepColumnLine(sweep);

    const unsigned jobs = study::resolveJobs(o.jobs, count);
    if (!o.quiet)
        std::fprintf(stderr, "sweep %s: %zu of %zu cases (shard %ld/%ld), %u threads\n",
                     shortenForMessage(sc.id, kMessageFieldChars).c_str(), count, total,
                     shard.index, shard.count, jobs);

    // a result lives from the job that ran it until its row is written: only the cases
    // finished ahead of the next row are held, so memory does not grow with the case count
    std::mutex pendingMutex;
    std::map<std::size_t, study::SweepCaseResult> pending;
    std::size_t failed = 0;
    study::RunControl control;
    control.jobs = jobs;
    if (!o.quiet)
        control.progress = [&](const study::Progress& p) {
            std::string status;
            double wall = 0;
            {
                std::lock_guard lock(pendingMutex);
                const auto& r = pending.at(p.index).result;
                status = r.ok() ? "done" : "FAILED: " + shortenForMessage(r.error);
                wall = r.wallSeconds;
            }
            std::fprintf(stderr, "[%zu/%zu] %s %s (%.1f s)\n", p.done, p.total,
                         sweep.label(range.begin + p.index).c_str(), status.c_str(), wall);
        };
    const auto t0 = Clock::now();
    study::runCases(
        count, control,
        [&](std::size_t i) {
            study::SweepCaseResult r = study::runSweepCase(sweep, range.begin + i);
            std::lock_guard lock(pendingMutex);
            pending.insert_or_assign(i, std::move(r));
        },
        [&](std::size_t i) {
            std::unique_lock lock(pendingMutex);
            auto node = pending.extract(i);
            lock.unlock();
            if (!node.mapped().result.ok()) ++failed;
            out << study::sweepCsvRow(sweep, node.mapped());
            out.flush();
        });
    try {
        file->commit();
    } catch (const OutputError& e) {
        throw CliError(ExitCode::kIo, e.what());
    }
    if (!o.quiet)
        std::fprintf(stderr, "sweep: %zu cases in %.1f s, %zu failed\n", count,
                     std::chrono::duration<double>(Clock::now() - t0).count(), failed);
    // the table is complete (failed rows say why), but a script must see that cases failed
    if (failed != 0)
        throw CliError(ExitCode::kSolver, std::to_string(failed) + " of " + std::to_string(count) +
                                              " cases failed (see their status column)");
}

}  // namespace

Command addSweepCommand(CLI::App& app) {
    auto opts = std::make_shared<SweepOptions>();
    auto* sub = app.add_subcommand(
        "sweep", "Grid of runs over one or two parameters; one CSV row of metrics per case");
    addScenarioOptions(*sub, opts->source, true);
    sub->add_option("--param", opts->params,
                    "Swept parameter key=SPEC, SPEC = a:b:n (linear), a:b:n:log or v1,v2,... "
                    "(once or twice; the first is the outer loop)")
        ->required()
        ->allow_extra_args(false)
        ->type_name("KEY=SPEC");
    sub->add_option("--jobs,-j", opts->jobs, "Parallel runs (default: all cores)")
        ->check(CLI::Range(1u, 4096u))
        ->type_name("N");
    sub->add_option("--shard", opts->shard,
                    "Run only the i-th of N contiguous slices of the case list (i/N, 1-based); "
                    "case indices stay global; the file opens with the study identity lines "
                    "that `heavelab-cli merge` checks")
        ->type_name("I/N");
    addCountShardsOption(*sub, opts->countShards);
    sub->add_flag("--header", opts->header,
                  "Accepted and ignored: every output has the column header");
    sub->add_option("--out,-o", opts->outFile,
                    "Write the table here instead of stdout (- = stdout)")
        ->type_name("FILE");
    sub->add_flag("-q,--quiet", opts->quiet, "No progress on stderr");
    sub->footer(
        "Columns: case (0-based global index), the swept keys, every metric, status\n"
        "(\"ok\" or the quoted error). Rows are in case order. Failing cases do not stop the\n"
        "sweep, but the exit code is then 3. With --shard, '#' lines before the columns give\n"
        "the study id, its definition and the block: heavelab-cli merge part*.csv -o all.csv\n"
        "joins the shards into the unsharded table.\n"
        "Example: heavelab-cli sweep --preset A3 --param k6=3.6e5:3.6e6:4:log "
        "--param k_bs=1e4,3e4 --set sub_on=true --out grid.csv");
    return {sub, [opts] { execute(*opts); }};
}

}  // namespace heavelab::cli
