// heavelab_session_bench: the live pipeline without the window (Google Benchmark).
//   Headless/A3        : Simulation + MetricsRecorder to 600 s (what heavelab-cli run does)
//   Worker/A3/<lanes>  : SimController at "as fast as possible" to 600 s: the worker thread with
//                        the run record, KPI windows, detectors and batches, the UI-thread
//                        RunStore taking the batches — everything but drawing
// Real-time factor = 600 s / the time per iteration; the live window adds the charts' drawing,
// measured from outside with `heavelab --run-for S --quit --speed max`.
#include <QCoreApplication>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>

#include <benchmark/benchmark.h>

#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "ui/session/sim_controller.h"

using namespace heavelab;
using namespace heavelab::ui;

namespace {

constexpr double kSimSeconds = 600.0;

void headless(benchmark::State& state) {
    Params p = presetById("A3").params;
    p.set(P::t_end, kSimSeconds);
    for (auto _ : state) {
        MetricsRecorder rec(p);
        runToEnd(p, rec);
        benchmark::DoNotOptimize(rec.metrics());
    }
    state.counters["RTF"] = benchmark::Counter(kSimSeconds, benchmark::Counter::kIsIterationInvariantRate);
}

void worker(benchmark::State& state) {
    QTemporaryDir dir;
    const auto lanes = static_cast<int>(state.range(0));
    for (auto _ : state) {
        SimController c(presetById("A3").params, nullptr, dir.path());
        if (lanes >= 2) c.addLane(presetById("I1").params);
        if (lanes >= 3) c.addLane(presetById("L1").params);
        QEventLoop loop;
        QObject::connect(&c, &SimController::stopTimeReached, &loop, &QEventLoop::quit);
        c.setStopTime(kSimSeconds);
        c.setSpeed(kAsFastAsPossible);
        c.start();
        loop.exec();
        state.PauseTiming();
        c.shutdown();
        state.ResumeTiming();
    }
    state.counters["RTF"] = benchmark::Counter(kSimSeconds, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RegisterBenchmark("Headless/A3", headless)->Unit(benchmark::kMillisecond)->UseRealTime();
    // lanes: 1 (A3), 2 (+ I1), 3 (+ L1), all on A3's sea, in lockstep
    benchmark::RegisterBenchmark("Worker/A3", worker)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
