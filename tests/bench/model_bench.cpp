// Speed of the model (Google Benchmark): a 300 s run of A1, A3 and I1 at the spec's tolerances
// (rtol 1e-8, atol 1e-9, max step 0.05 s, 200 Hz output), with the metrics recorder attached as
// the CLI has it. Counters: real-time factor (simulated s per wall s), CVODE steps, RHS calls.
// Issue 8: the small-signal model and its frequency response for one lane (model built from the
// parameters, 400 log-spaced frequencies 0.02-20 Hz, every output), target <= 20 ms.
#include <benchmark/benchmark.h>

#include "model/frequency_response.h"
#include "model/linear_model.h"
#include "model/metrics.h"
#include "model/scenario.h"
#include "model/simulation.h"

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
BENCHMARK(BM_AdvanceChunk_A3)->Unit(benchmark::kMicrosecond)->Repetitions(3)->ReportAggregatesOnly(true)->UseRealTime();

BENCHMARK_MAIN();
