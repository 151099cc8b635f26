// Scaling of the study runner (target: two jobs on two cores >= 1.8x one job, tables
// identical): a fixed sweep of 8 A3 cases of 300 s (k6 log-spaced 1e6..4e6, metrics recorded as
// in `heavelab-cli sweep`) run with 1 and 2 jobs. Wall time per study; counters: cases per wall
// second and the machine's 1-minute load average at the start (other processes share the
// cores, so a speed-up below 2 may be theirs), and cpu_ms_per_case, the thread CPU time of a
// case: equal for 1 and 2 jobs when the jobs share nothing (no lock, allocator or cache
// contention), whatever the load. The identity of the tables for 1, 2 and 3 jobs is
// asserted by tests/model/study/study_test.cpp, not here.
//
// A site's uptime (BM_ScatterA3I1_3h): a 10 Hs x 10 Tp scatter diagram with every cell p > 0
// (Hs 0.5..5 m, Tp 5..14 s), 3 seeds, 3-hour sea states (--duration 10800), two lanes (A3 and
// I1 on A3's sea), 2 jobs: 600 runs of 10 900 s, as `heavelab-cli operability --preset A3
// --with I1 --scatter FILE --seeds 3 --duration 10800 -j 2`. The argument is the number of
// cells run (100 = the whole diagram, 2 = its first two cells, to time on a shared machine and
// scale); counters: wall seconds per cell and the thread CPU time of a case.
#include <benchmark/benchmark.h>

#include <atomic>
#include <cstdlib>
#include <ctime>
#include <optional>
#include <sstream>
#include <vector>

#include "model/io/scenario.h"
#include "model/run/lanes.h"
#include "model/study/operability.h"
#include "model/study/runner.h"
#include "model/study/scatter_diagram.h"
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

study::ScatterDiagram fullDiagram() {
    std::ostringstream csv;
    csv << "Hs\\Tp";
    for (int k = 0; k < 10; ++k) csv << ',' << 5 + k;
    for (int i = 0; i < 10; ++i) {
        csv << '\n' << 0.5 * (i + 1);
        for (int k = 0; k < 10; ++k) csv << ",1";
    }
    csv << '\n';
    return study::parseScatterDiagram(csv.str(), "10x10");
}

void BM_ScatterA3I1_3h(benchmark::State& state) {
    const study::ScatterDiagram d = fullDiagram();
    study::OperabilityRequest rq;
    rq.scatter = &d;
    rq.seeds = 3;
    rq.duration = 10800;
    const Params a = presetById("A3").params;
    const Params b = onTheSeaOf(presetById("I1").params, a);
    const study::OperabilityStudy lanes[2] = {study::makeOperabilityStudy(a, {}, rq),
                                              study::makeOperabilityStudy(b, {}, rq)};
    const auto cells = static_cast<std::size_t>(state.range(0));
    study::RunControl c;
    c.jobs = 2;
    std::atomic<long long> cpuNs{0};
    std::size_t failed = 0;
    for (auto _ : state) {
        for (const auto& st : lanes) {
            const std::size_t n = cells * static_cast<std::size_t>(st.seeds);
            std::vector<std::optional<study::CaseResult>> slots(n);
            study::runCases(
                n, c,
                [&](std::size_t i) {
                    timespec t0{}, t1{};
                    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t0);
                    slots[i] = study::runCase(st.paramsFor(st.at(i)), st.events);
                    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t1);
                    cpuNs += (t1.tv_sec - t0.tv_sec) * 1'000'000'000LL + (t1.tv_nsec - t0.tv_nsec);
                },
                [&](std::size_t i) { failed += slots[i]->ok() ? 0 : 1; });
        }
    }
    if (failed != 0) state.SkipWithError("a case failed");
    const double cases = static_cast<double>(2 * cells * 3 * static_cast<std::size_t>(state.iterations()));
    state.counters["cpu_s_per_case"] = 1e-9 * static_cast<double>(cpuNs.load()) / cases;
    state.counters["cells"] = static_cast<double>(cells);
}

}  // namespace

BENCHMARK(BM_ScatterA3I1_3h)->Arg(2)->Arg(100)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

BENCHMARK(BM_Sweep8xA3_300s)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseRealTime();

BENCHMARK_MAIN();
