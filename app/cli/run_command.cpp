#include "run_command.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "model/io/csv_writer.h"
#include "model/analysis/metrics.h"
#include "model/util/output_file.h"
#include "model/training/scoring.h"
#include "model/run/simulation.h"
#include "model/util/text_limits.h"
#include "progress.h"
#include "spectra_output.h"

namespace heavelab::cli {
namespace {

// Simulated time per advanceTo() call: short enough for live progress, long enough that the
// per-call overhead is negligible. Fixed (not tied to the terminal) so output never depends
// on how the run was watched.
constexpr double kChunkSeconds = 2.0;

struct RunOptions {
    ScenarioOptions source;
    std::string csvFile;
    std::string metricsFile;
    std::string saveScenarioFile;
    bool score = false;      // --score: assess the run (scoring.h), JSON to stdout or --score-out
    std::string scoreFile;   // --score-out (implies --score)
    SpectraOptions spectra;  // --psd, --psd-out, --psd-resolution, --peaks, --peaks-duration
    bool stats = false;
    bool quiet = false;
};

// Feeds every sample to the CSV writer (if any) and the metrics recorder.
class TeeSink : public SampleSink {
public:
    TeeSink(SampleSink* csv, SampleSink& metrics, Scorer* scorer, SpectraRecorder* spectra)
        : csv_(csv), metrics_(metrics), scorer_(scorer), spectra_(spectra) {}
    void onSample(const Sample& s) override {
        if (csv_ != nullptr) csv_->onSample(s);
        metrics_.onSample(s);
        if (scorer_ != nullptr) scorer_->onSample(s);
        if (spectra_ != nullptr) spectra_->onSample(s);
    }
    void onScheduledEvent(const ScenarioEvent& e, double t) override {
        if (scorer_ != nullptr) scorer_->onEvent(e, t);
    }
    void onEvent(const ContactEvent& e) override {
        if (csv_ != nullptr) csv_->onEvent(e);
        metrics_.onEvent(e);
    }
private:
    SampleSink* csv_;
    SampleSink& metrics_;
    Scorer* scorer_;
    SpectraRecorder* spectra_;
};

nlohmann::ordered_json metricsJson(const MetricList& metrics) {
    auto j = nlohmann::ordered_json::object();
    for (const auto& [name, value] : metrics) j[name] = value;
    return j;
}

void printStats(const SolverStats& s, double wallSeconds, double simSeconds) {
    std::fprintf(stderr,
                 "solver: steps %ld, rhs evals %ld, jacobians %ld, lin setups %ld, "
                 "err test fails %ld, nonlin conv fails %ld, roots %ld "
                 "(lift-offs %ld, touch-downs %ld), reinits %ld\n"
                 "wall time %.3f s (%.1fx real time)\n",
                 s.steps, s.rhsEvals, s.jacEvals, s.linSetups, s.errTestFails, s.nonlinConvFails,
                 s.roots, s.liftOffs, s.touchDowns, s.reinits, wallSeconds,
                 wallSeconds > 0 ? simSeconds / wallSeconds : 0.0);
}

// Chunk ends on the output grid (k * dt_out), the last one exactly t_end.
double chunkEnd(long chunk, long samplesPerChunk, double dtOut, double tEnd) {
    const double t = static_cast<double>(chunk * samplesPerChunk) * dtOut;
    return std::min(t, tEnd);
}

void execute(const RunOptions& o) {
    // metrics go to stdout unless --metrics names a file, so stdout counts as an output then;
    // with --score and no --score-out the score takes stdout and metrics need --metrics FILE
    const bool score = o.score || !o.scoreFile.empty();
    const std::string scorePath = score ? (o.scoreFile.empty() ? "-" : o.scoreFile) : "";
    const std::string metricsPath =
        !o.metricsFile.empty() ? o.metricsFile : (scorePath == "-" ? "" : "-");
    std::vector<NamedPath> paths{{"--scenario", o.source.scenarioFile, false},
                                 {"--csv", o.csvFile, true},
                                 {"--metrics", metricsPath, true},
                                 {"--score-out", scorePath, true},
                                 {"--save-scenario", o.saveScenarioFile, true}};
    for (NamedPath& n : spectraPaths(o.spectra)) paths.push_back(std::move(n));
    checkDistinctPaths(paths);
    Scenario sc = resolveScenario(o.source);
    const Params& p = sc.params;

    std::unique_ptr<Simulation> sim;
    std::unique_ptr<MetricsRecorder> recorder;
    std::unique_ptr<Scorer> scorer;
    try {
        // --set / --t-end came after the file's own checks: the events must still fit
        validateEvents(p, sc.events);
        sim = std::make_unique<Simulation>(p);
        sim->setEventSchedule(EventSchedule(sc.events));
        recorder = std::make_unique<MetricsRecorder>(p);  // refuses a window it cannot keep
        // a scenario without a "scoring" section is scored by the default rules
        if (score) scorer = std::make_unique<Scorer>(sc.scoring.value_or(ScoringConfig{}), p, sc.events);
    } catch (const std::invalid_argument& e) {  // includes BalanceError
        throw CliError(ExitCode::kBadInput, e.what());
    }
    // saved once everything is checked (a refused scenario never replaces a file) and before
    // the run, so a run that fails in the solver can still be reproduced from the file
    if (auto f = openOutput(o.saveScenarioFile)) {
        f->stream() << scenarioToJson(sc);
        commitOutput(*f);
    }
    if (recorder->windowEmpty())
        std::fprintf(stderr, "heavelab-cli: warning: %s\n", recorder->emptyWindowWarning().c_str());
    // outputs opened before the run, so an unwritable path fails in milliseconds, not after it
    std::unique_ptr<OutputFile> csvFile = openOutput(o.csvFile);
    std::unique_ptr<CsvSink> csv;
    if (csvFile) csv = std::make_unique<CsvSink>(csvFile->stream());
    std::unique_ptr<OutputFile> metricsFile = openOutput(metricsPath);
    std::unique_ptr<OutputFile> scoreFile = openOutput(scorePath);
    SpectraRecorder spectra(o.spectra, p);
    TeeSink sink(csv.get(), *recorder, scorer.get(), spectra.active() ? &spectra : nullptr);

    const double tEnd = p[P::t_end];
    const double dtOut = p[P::dt_out];
    const long perChunk = std::max(1L, std::lround(kChunkSeconds / dtOut));
    RunProgress progress("run " + shortenForMessage(sc.id, kMessageFieldChars), tEnd, o.quiet);
    const auto wall0 = std::chrono::steady_clock::now();
    try {
        for (long chunk = 1;; ++chunk) {
            const double t = chunkEnd(chunk, perChunk, dtOut, tEnd);
            sim->advanceTo(t, sink);
            progress.update(t);
            if (t >= tEnd) break;
        }
    } catch (const SimulationError& e) {
        progress.finish();
        throw CliError(ExitCode::kSolver, "simulation failed at t = " + formatNumber(e.time()) +
                                              " s: " + e.what());
    }
    progress.finish();
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    if (o.stats) printStats(sim->stats(), wall, tEnd);

    if (csvFile) commitOutput(*csvFile);
    spectra.finish(o.quiet);
    // NaN metrics (empty window) are written as null
    if (metricsFile) {
        metricsFile->stream() << metricsJson(recorder->metrics()).dump(2) << "\n";
        commitOutput(*metricsFile);
    }
    if (scoreFile) {
        scoreFile->stream() << scoreReportToJson(scorer->report());
        commitOutput(*scoreFile);
    }
}

}  // namespace

Command addRunCommand(CLI::App& app) {
    auto opts = std::make_shared<RunOptions>();
    auto* sub = app.add_subcommand("run", "Run one scenario to t_end; metrics JSON to stdout "
                                          "(or --metrics), trajectory CSV with --csv");
    addScenarioOptions(*sub, opts->source, true);
    sub->add_option("--csv", opts->csvFile,
                    "Write the output signals (header with units); - for stdout")
        ->type_name("FILE");
    sub->add_option("--metrics", opts->metricsFile,
                    "Write the metrics JSON here instead of stdout (- = stdout)")
        ->type_name("FILE");
    sub->add_option("--save-scenario", opts->saveScenarioFile,
                    "Write the fully resolved scenario (every key) that reproduces this run")
        ->type_name("FILE");
    sub->add_flag("--score", opts->score,
                  "Score the run (the scenario's \"scoring\" section, else the default rules): "
                  "JSON {\"score\", \"rules\"} to stdout, which then carries no metrics");
    sub->add_option("--score-out", opts->scoreFile,
                    "Write the score JSON here (implies --score; - = stdout)")
        ->type_name("FILE");
    addSpectraOptions(*sub, opts->spectra);
    sub->add_flag("--stats", opts->stats, "Print solver statistics and wall time on stderr");
    sub->add_flag("-q,--quiet", opts->quiet, "No progress on stderr");
    sub->footer("Example: heavelab-cli run --preset A1 --set k6=2e6 --t-end 120 --csv a1.csv --stats\n"
                "Exercise: heavelab-cli run --scenario resources/exercises/EX1.json --score\n"
                "Spectrum: heavelab-cli run --preset J1 --psd bit_load --psd-out bit_psd.csv --peaks peaks.json");
    return {sub, [opts] { execute(*opts); }};
}

}  // namespace heavelab::cli
