// Speed of the model (Google Benchmark): a 300 s run of A1, A3 and I1 at the spec's tolerances
// (rtol 1e-8, atol 1e-9, max step 0.05 s, 200 Hz output), with the metrics recorder attached as
// the CLI has it. Counters: real-time factor (simulated s per wall s), CVODE steps, RHS calls.
// "A3 300 s case as in a sweep" (Simulation + MetricsRecorder + metrics(), CPU
// time of the process, target <= 60 ms) and the whole `heavelab-cli run --preset A3` process
// (posix_spawn, output to /dev/null, CPU time from wait4's rusage, target <= 1.15 x the
// in-process case). Each iteration of the latter also runs the in-process case right before
// the process, so the counter in_process_ms and the ratios process_over_in_process (median of
// the pairs) and min_process_over_min_in_process (of the fastest of each) compare the two
// under the same machine load. The CLI path comes from HEAVELAB_CLI (default: the build
// tree's app/heavelab-cli).
// The small-signal model and its frequency response for one lane (model built from the
// parameters, 400 log-spaced frequencies 0.02-20 Hz, every output), target <= 20 ms.
#include <benchmark/benchmark.h>

#include <fcntl.h>
#include <sched.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "model/analysis/frequency_response.h"
#include "model/analysis/linear_model.h"
#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

namespace {

using namespace heavelab;

void runPreset(benchmark::State& state, const char* id) {
    const Params p = presetById(id).params;
    SolverStats st;
    for (auto _ : state) {
        MetricsRecorder rec(p);
        Simulation sim(p);
        sim.advanceTo(p[P::t_end], rec);
        benchmark::DoNotOptimize(rec.metrics());
        st = sim.stats();
    }
    const double simulated = p[P::t_end] * static_cast<double>(state.iterations());
    state.counters["realtime_x"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
    state.counters["steps"] = static_cast<double>(st.steps);
    state.counters["rhs_evals"] = static_cast<double>(st.rhsEvals);
    state.counters["jac_evals"] = static_cast<double>(st.jacEvals);
}

void BM_Run300s_A1(benchmark::State& s) { runPreset(s, "A1"); }
void BM_Run300s_A3(benchmark::State& s) { runPreset(s, "A3"); }
void BM_Run300s_I1(benchmark::State& s) { runPreset(s, "I1"); }

double threadCpuSeconds() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// One sweep case: a fresh Simulation and MetricsRecorder, run to t_end, metrics computed.
SolverStats sweepCase(const Params& p) {
    MetricsRecorder rec(p);
    Simulation sim(p);
    sim.advanceTo(p[P::t_end], rec);
    const MetricList m = rec.metrics();
    benchmark::DoNotOptimize(m.data());
    return sim.stats();
}

void BM_SweepCase300s_A3(benchmark::State& state) {
    const Params p = presetById("A3").params;
    SolverStats st;
    for (auto _ : state) st = sweepCase(p);
    state.counters["steps"] = static_cast<double>(st.steps);
    state.counters["rhs_evals"] = static_cast<double>(st.rhsEvals);
    state.counters["jac_evals"] = static_cast<double>(st.jacEvals);
    state.counters["lin_setups"] = static_cast<double>(st.linSetups);
}

double cpuSeconds(const rusage& r) {
    return static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
           1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
}

// The whole `heavelab-cli run --preset A3 -q` process: its user + system CPU time (rusage of
// the child) is the iteration time (manual timing), page faults a counter. posix_spawn (vfork
// semantics) so that the child is not charged for copying this process's page tables, which a
// fork would do; a shell or a job scheduler starting the CLI has a small image to copy.
void BM_CliRunProcess_A3(benchmark::State& state) {
    const char* env = std::getenv("HEAVELAB_CLI");
    const std::string cli = env != nullptr ? env : HEAVELAB_CLI_PATH;
    const Params p = presetById("A3").params;
    posix_spawn_file_actions_t io;
    posix_spawn_file_actions_init(&io);
    posix_spawn_file_actions_addopen(&io, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_addopen(&io, 2, "/dev/null", O_WRONLY, 0);
    std::string a0 = cli, a1 = "run", a2 = "--preset", a3 = "A3", a4 = "-q";
    char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), a4.data(), nullptr};
    // both on one CPU (the child inherits the mask): the two vCPUs of a VM can run at
    // different speeds, depending on what else their host cores run
    cpu_set_t saved, one;
    sched_getaffinity(0, sizeof saved, &saved);
    CPU_ZERO(&one);
    CPU_SET(std::max(0, sched_getcpu()), &one);
    sched_setaffinity(0, sizeof one, &one);
    double faults = 0, inProcessTotal = 0;
    double inProcessMin = 1e300, processMin = 1e300;
    std::vector<double> ratios;  // process / in-process, one per adjacent pair
    for (auto _ : state) {
        state.PauseTiming();
        const double t0 = threadCpuSeconds();
        sweepCase(p);
        const double inProcess = threadCpuSeconds() - t0;
        inProcessTotal += inProcess;
        inProcessMin = std::min(inProcessMin, inProcess);
        state.ResumeTiming();
        pid_t pid = 0;
        int status = 0;
        rusage ru{};
        if (posix_spawn(&pid, cli.c_str(), &io, nullptr, argv, environ) != 0 ||
            wait4(pid, &status, 0, &ru) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
            state.SkipWithError(("cannot run " + cli).c_str());
            break;
        }
        state.SetIterationTime(cpuSeconds(ru));
        ratios.push_back(cpuSeconds(ru) / inProcess);
        processMin = std::min(processMin, cpuSeconds(ru));
        faults = static_cast<double>(ru.ru_minflt + ru.ru_majflt);
    }
    posix_spawn_file_actions_destroy(&io);
    sched_setaffinity(0, sizeof saved, &saved);
    const double n = static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
    state.counters["page_faults"] = faults;
    state.counters["in_process_ms"] = 1e3 * inProcessTotal / n;
    // the median of the pairs: a pair is measured within ~0.15 s, so a change of the machine's
    // load (other VMs on the host) moves few pairs, whereas it would move a ratio of totals
    std::sort(ratios.begin(), ratios.end());
    state.counters["process_over_in_process"] = ratios.empty() ? 0.0 : ratios[ratios.size() / 2];
    // and of the fastest of each: the other VMs on a host only ever add time
    state.counters["min_process_over_min_in_process"] = ratios.empty() ? 0.0 : processMin / inProcessMin;
}

// One output-interval chunk as the GUI worker advances it (cost per 5 ms of simulated time).
void BM_AdvanceChunk_A3(benchmark::State& state) {
    const Params p = presetById("A3").params;
    Simulation sim(p);
    struct Null : SampleSink {
        void onSample(const Sample&) override {}
    } sink;
    sim.advanceTo(100.0, sink);
    double t = 100.0;
    for (auto _ : state) {
        t += 0.1;
        if (t > 1e5) break;
        sim.advanceTo(t, sink);
    }
    state.counters["realtime_x"] =
        benchmark::Counter(0.1 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// One lane of the Bode view: linearise, then H at 400 frequencies for every output.
void freqLane(benchmark::State& state, const char* id, bool bothInputs) {
    const Params p = presetById(id).params;
    const auto f = logFrequencyGrid(kDefaultFreqMinHz, kDefaultFreqMaxHz, kDefaultFreqCount);
    for (auto _ : state) {
        const LinearModel m = buildLinearModel(p);
        FrequencyResponse r = frequencyResponse(m, "heave", f);
        benchmark::DoNotOptimize(r.outputs.data());
        if (bothInputs) {
            r = frequencyResponse(m, "seal_force", f);
            benchmark::DoNotOptimize(r.outputs.data());
        }
    }
}

void BM_FreqLane400_A3(benchmark::State& s) { freqLane(s, "A3", false); }
void BM_FreqLane400_I1(benchmark::State& s) { freqLane(s, "I1", false); }
void BM_FreqLane400BothInputs_I1(benchmark::State& s) { freqLane(s, "I1", true); }

}  // namespace

BENCHMARK(BM_FreqLane400_A3)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_FreqLane400_I1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_FreqLane400BothInputs_I1)->Unit(benchmark::kMillisecond)->Repetitions(7)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_Run300s_A1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_Run300s_A3)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_Run300s_I1)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime();
BENCHMARK(BM_SweepCase300s_A3)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true)->MeasureProcessCPUTime();
BENCHMARK(BM_CliRunProcess_A3)->Unit(benchmark::kMillisecond)->Iterations(9)->Repetitions(5)->ReportAggregatesOnly(true)->UseManualTime();
BENCHMARK(BM_AdvanceChunk_A3)->Unit(benchmark::kMicrosecond)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();

BENCHMARK_MAIN();
