// heavelab_ui_bench: cost of one refresh of the four live charts (Google Benchmark).
//   Refresh/<window>        : decimation (min/max per pixel column) + one replace() per series
//                             + axis updates, i.e. what the 25 Hz UI timer does per frame
//   RefreshPaint/<window>   : the same plus a synchronous repaint of the four chart viewports
// The run store holds 600 s of a real A3 run (full 200 Hz, the record files); each iteration scrolls the view by
// 40 ms, as following live does. Run with QT_QPA_PLATFORM=offscreen (the default here when no
// platform is set) or under Xvfb; use --benchmark_repetitions=5 for medians.
#include <QApplication>

#include <benchmark/benchmark.h>

#include <cstdlib>
#include <vector>

#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include <QTemporaryDir>

#include "ui/session/event_detectors.h"
#include "ui/session/run_record.h"
#include "ui/session/run_store.h"
#include "ui/views/plot_panel.h"

using namespace heavelab;
using namespace heavelab::ui;

namespace {

PlotPanel* gPanel = nullptr;
RunStore* gStore = nullptr;

void fillStore(RecordWriter& writer, RunStore& store, double seconds) {
    struct Collect : SampleSink {
        RecordWriter* w = nullptr;
        SimBatch batch;
        StrokeReversalDetector rev;
        LiftOffDetector lift;
        void onSample(const Sample& s) override {
            w->append(s);
            if (auto m = rev.feed(s.t, s.s.stroke)) batch.markers.push_back(*m);
            if (auto m = lift.feed(s.t, s.s.bitLoad)) batch.markers.push_back(*m);
        }
    } sink;
    sink.w = &writer;
    writer.begin(1);
    sink.batch.runId = 1;
    Params p = presetById("A3").params;
    p.set(P::t_end, seconds);
    runToEnd(p, sink);
    writer.flush();
    sink.batch.rows = writer.writtenRows();
    store.apply(sink.batch);
}

void scrollingRefresh(benchmark::State& state, bool paint) {
    const double window = static_cast<double>(state.range(0));
    const double tLast = gStore->lastTime();
    double t1 = tLast - 60.0;  // leave room to scroll forward
    if (t1 - window < gStore->firstTime()) t1 = gStore->firstTime() + window;
    const double tStart = t1;
    long points = 0;
    for (auto _ : state) {
        gPanel->setView(t1 - window, t1);
        gPanel->refreshNow();
        if (paint) gPanel->repaintNow();
        points += gPanel->pointCount();
        t1 += 0.04;
        if (t1 > tLast) t1 = tStart;
    }
    state.counters["points"] =
        benchmark::Counter(static_cast<double>(points), benchmark::Counter::kAvgIterations);
}

}  // namespace

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") && qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);

    QTemporaryDir dir;
    RecordWriter writer(dir.path());
    RunStore store(dir.path());
    fillStore(writer, store, 600.0);
    PlotPanel panel;
    panel.setStore(&store);
    panel.resize(1260, 860);  // the chart area of the 1600x1000 window
    panel.show();
    QApplication::processEvents();
    QApplication::processEvents();
    gPanel = &panel;
    gStore = &store;

    for (int w : {10, 60, 600}) {
        benchmark::RegisterBenchmark("Refresh", [](benchmark::State& s) { scrollingRefresh(s, false); })
            ->Arg(w)->Unit(benchmark::kMillisecond);
        benchmark::RegisterBenchmark("RefreshPaint", [](benchmark::State& s) { scrollingRefresh(s, true); })
            ->Arg(w)->Unit(benchmark::kMillisecond);
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
