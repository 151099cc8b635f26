// heavelab_session_bench: the live pipeline without the window (Google Benchmark).
//   Headless/A3        : Simulation + MetricsRecorder to 600 s (what heavelab-cli run does)
//   Worker/A3          : SimController at "as fast as possible" to 600 s: the worker thread with
//                        the run record, KPI windows, detectors and batches, the UI-thread
//                        RunStore taking the batches — everything but drawing
// Real-time factor = 600 s / the time per iteration; the live window adds the charts' drawing,
// measured from outside with `heavelab --run-for S --quit --speed max`.
#include <QCoreApplication>
#include <QEventLoop>
#include <QTemporaryDir>
#include <QTimer>

#include <benchmark/benchmark.h>

#include "model/metrics.h"
#include "model/scenario.h"
#include "model/simulation.h"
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
    for (auto _ : state) {
        SimController c(presetById("A3").params, nullptr, dir.path());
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
    benchmark::RegisterBenchmark("Worker/A3", worker)->Unit(benchmark::kMillisecond)->UseRealTime();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
