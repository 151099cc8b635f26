// Scaling of the study runner (target: two jobs on two cores >= 1.8x one job, tables
// identical): a fixed sweep of 8 A3 cases of 300 s (k6 log-spaced 1e6..4e6, metrics recorded as
// in `heavelab-cli sweep`) run with 1 and 2 jobs. Wall time per study; counters: cases per wall
// second and the machine's 1-minute load average at the start (other processes share the
// cores, so a speed-up below 2 may be theirs), and cpu_ms_per_case, the thread CPU time of a
// case: equal for 1 and 2 jobs when the jobs share nothing (no lock, allocator or cache
// contention), whatever the load. The identity of the tables for 1, 2 and 3 jobs is
// asserted by tests/model/study/study_test.cpp, not here.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <vector>

#include "model/io/scenario.h"
#include "model/study/runner.h"
#include "model/study/sweep.h"

namespace {

using namespace heavelab;

const study::Sweep& fixedSweep() {
    static const study::Sweep s =
        study::makeSweep(presetById("A3").params, {}, {"k6=1e6:4e6:8:log"});
    return s;
}

void BM_Sweep8xA3_300s(benchmark::State& state) {
    const auto& s = fixedSweep();
    study::RunControl c;
    c.jobs = static_cast<unsigned>(state.range(0));
    double load[1] = {0};
    getloadavg(load, 1);
    std::size_t failed = 0;
    std::atomic<long long> cpuNs{0};
    auto threadCpuNs = [] {
        timespec ts{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
        return static_cast<long long>(ts.tv_sec) * 1'000'000'000LL + ts.tv_nsec;
    };
    for (auto _ : state) {
        // runSweep's work, with each case's thread CPU time taken around it
        std::vector<std::optional<study::SweepCaseResult>> slots(s.caseCount());
        study::runCases(
            s.caseCount(), c,
            [&](std::size_t i) {
                const long long t0 = threadCpuNs();
                slots[i] = study::runSweepCase(s, i);
                cpuNs += threadCpuNs() - t0;
            },
            [&](std::size_t i) {
                failed += slots[i]->result.ok() ? 0 : 1;
                benchmark::DoNotOptimize(slots[i]->result.metrics.data());
            });
    }
    if (failed != 0) state.SkipWithError("a case failed");
    state.counters["cases_per_s"] = benchmark::Counter(
        static_cast<double>(s.caseCount() * state.iterations()), benchmark::Counter::kIsRate);
    state.counters["load1"] = load[0];
    state.counters["cpu_ms_per_case"] =
        1e-6 * static_cast<double>(cpuNs.load()) /
        static_cast<double>(s.caseCount() * static_cast<std::size_t>(state.iterations()));
}

}  // namespace

BENCHMARK(BM_Sweep8xA3_300s)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

BENCHMARK_MAIN();
