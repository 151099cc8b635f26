#include "sweep_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <iostream>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "model/metrics.h"
#include "model/output_file.h"
#include "model/simulation.h"
#include "model/text_limits.h"
#include "sweep_grid.h"

namespace heavelab::cli {
namespace {

struct SweepOptions {
    ScenarioOptions source;
    std::vector<std::string> params;
    unsigned jobs = 0;  // 0 = all cores
    std::string shard = "1/1";
    std::string outFile;
    bool header = false;
    bool quiet = false;
};

struct CaseResult {
    std::vector<std::string> sweptValues;  // column text of the swept keys
    MetricList metrics;
    std::string error;  // empty = ok
    double wallSeconds = 0;
};

using Clock = std::chrono::steady_clock;


std::string columnText(const Params& p, const ParamSpec& spec) {
    if (spec.kind == ParamKind::kChoice)
        return std::string(paramChoices(spec.id)[static_cast<std::size_t>(p[spec.id])]);
    return formatNumber(p[spec.id]);
}

CaseResult runCase(const Params& base, const std::vector<SweepAxis>& axes, std::size_t index) {
    const auto t0 = Clock::now();
    CaseResult r;
    Params p = base;
    const auto coord = caseCoordinates(axes, index);
    try {
        for (std::size_t k = 0; k < axes.size(); ++k) {
            p.setFromString(axes[k].spec->key, axes[k].values[coord[k]]);
            r.sweptValues.push_back(columnText(p, *axes[k].spec));
        }
        Simulation sim(p);
        MetricsRecorder recorder(p);
        sim.advanceTo(p[P::t_end], recorder);
        r.metrics = recorder.metrics();
    } catch (const SimulationError& e) {
        r.error = "simulation failed at t = " + formatNumber(e.time()) + " s: " + e.what();
    } catch (const std::exception& e) {
        r.error = e.what();
    }
    r.sweptValues.resize(axes.size());
    r.wallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
}

std::string caseLabel(const std::vector<SweepAxis>& axes, std::size_t index) {
    std::string s;
    const auto coord = caseCoordinates(axes, index);
    for (std::size_t k = 0; k < axes.size(); ++k) {
        if (k != 0) s += ' ';
        s.append(axes[k].spec->key).append("=").append(axes[k].values[coord[k]]);
    }
    return s;
}

void writeHeader(std::ostream& out, const std::vector<SweepAxis>& axes,
                 const std::vector<std::string>& names) {
    out << "case";
    for (const auto& a : axes) out << ',' << a.spec->key;
    for (const auto& n : names) out << ',' << csvField(n);
    out << ",status\n";
}

void writeRow(std::ostream& out, std::size_t index, const CaseResult& r,
              const std::vector<std::string>& names) {
    out << index;
    for (const auto& v : r.sweptValues) out << ',' << csvField(v);
    for (const auto& n : names) {
        out << ',';
        const auto it = std::find_if(r.metrics.begin(), r.metrics.end(),
                                     [&](const auto& m) { return m.first == n; });
        if (it != r.metrics.end()) out << formatNumber(it->second);
    }
    out << ',' << (r.error.empty() ? std::string("ok") : csvQuote(shortenForMessage(r.error)))
        << '\n';
}

std::vector<SweepAxis> buildAxes(const SweepOptions& o, const Params& base) {
    if (o.params.size() > 2)
        throw CliError(ExitCode::kBadInput, "--param: at most two parameters can be swept");
    std::vector<SweepAxis> axes;
    std::set<std::string_view> keys;
    for (const auto& text : o.params) {
        SweepAxis a = parseSweepAxis(text);
        if (!keys.insert(a.spec->key).second)
            throw CliError(ExitCode::kBadInput,
                           "--param: '" + std::string(a.spec->key) + "' is swept twice");
        // every value is range-checked now, so a typo fails before hours of runs
        for (const auto& v : a.values) {
            Params p = base;
            try {
                p.setFromString(a.spec->key, v);
            } catch (const std::invalid_argument& e) {
                throw CliError(ExitCode::kBadInput, "--param '" + text + "': " + e.what());
            }
        }
        axes.push_back(std::move(a));
    }
    return axes;
}

void execute(const SweepOptions& o) {
    checkDistinctPaths({{"--scenario", o.source.scenarioFile, false}, {"--out", o.outFile, true}});
    const Scenario sc = resolveScenario(o.source);
    const auto axes = buildAxes(o, sc.params);
    const Shard shard = parseShard(o.shard);
    const std::size_t total = caseCount(axes);
    const CaseRange range = shardRange(total, shard);
    const std::size_t count = range.end - range.begin;
    // every 12.3 name, sub-only ones included, so every case and every shard has the same columns
    const auto names = metricNames(true);

    std::unique_ptr<OutputFile> file;
    try {
        file = std::make_unique<OutputFile>(o.outFile.empty() ? "-" : o.outFile);
    } catch (const OutputError& e) {
        throw CliError(ExitCode::kIo, e.what());
    }
    std::ostream& out = file->stream();
    if (shard.index == 1 || o.header) writeHeader(out, axes, names);

    unsigned jobs = o.jobs != 0 ? o.jobs : std::max(1u, std::thread::hardware_concurrency());
    jobs = static_cast<unsigned>(std::min<std::size_t>(jobs, std::max<std::size_t>(count, 1)));
    if (!o.quiet)
        std::fprintf(stderr, "sweep %s: %zu of %zu cases (shard %ld/%ld), %u threads\n",
                     shortenForMessage(sc.id, kMessageFieldChars).c_str(), count, total,
                     shard.index, shard.count, jobs);

    // workers take the next case index; the main thread alone prints and writes rows, in
    // case order, as soon as the next one in order is done
    std::vector<std::optional<CaseResult>> results(count);
    std::vector<char> ready(count, 0);  // main thread only: result i was handed over
    std::deque<std::size_t> finished;
    std::mutex mutex;
    std::condition_variable cv;
    std::atomic<std::size_t> next{range.begin};
    const auto t0 = Clock::now();
    std::size_t failed = 0;
    {
        // jthread: on an exception below, stop is requested and the workers are joined
        std::vector<std::jthread> workers;
        for (unsigned w = 0; w < jobs; ++w)
            workers.emplace_back([&](std::stop_token stop) {
                while (!stop.stop_requested()) {
                    const std::size_t i = next++;
                    if (i >= range.end) return;
                    CaseResult r = runCase(sc.params, axes, i);
                    std::lock_guard lock(mutex);
                    results[i - range.begin] = std::move(r);
                    finished.push_back(i);
                    cv.notify_one();
                }
            });
        std::size_t done = 0;
        std::size_t written = range.begin;
        while (done < count) {
            std::deque<std::size_t> batch;
            {
                std::unique_lock lock(mutex);
                cv.wait(lock, [&] { return !finished.empty(); });
                batch.swap(finished);
            }
            for (std::size_t i : batch) {
                ++done;
                ready[i - range.begin] = 1;
                const CaseResult& r = *results[i - range.begin];
                if (!r.error.empty()) ++failed;
                if (!o.quiet)
                    std::fprintf(stderr, "[%zu/%zu] %s %s (%.1f s)\n", done, count,
                                 caseLabel(axes, i).c_str(),
                                 r.error.empty()
                                     ? "done"
                                     : ("FAILED: " + shortenForMessage(r.error)).c_str(),
                                 r.wallSeconds);
            }
            while (written < range.end && ready[written - range.begin]) {
                writeRow(out, written, *results[written - range.begin], names);
                results[written - range.begin].reset();  // keep memory flat on big sweeps
                ++written;
            }
            out.flush();
        }
    }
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
                    "case indices stay global, the header is written by shard 1 only")
        ->type_name("I/N");
    sub->add_flag("--header", opts->header, "Write the CSV header whatever the shard");
    sub->add_option("--out,-o", opts->outFile,
                    "Write the table here instead of stdout (- = stdout)")
        ->type_name("FILE");
    sub->add_flag("-q,--quiet", opts->quiet, "No progress on stderr");
    sub->footer(
        "Columns: case (0-based global index), the swept keys, every spec 12.3 metric, status\n"
        "(\"ok\" or the quoted error). Rows are in case order. Failing cases do not stop the\n"
        "sweep, "
        "but the exit code is then 3.\n"
        "Example: heavelab-cli sweep --preset A3 --param k6=3.6e5:3.6e6:4:log "
        "--param k_bs=1e4,3e4 --set sub_on=true --out grid.csv");
    return {sub, [opts] { execute(*opts); }};
}

}  // namespace heavelab::cli
