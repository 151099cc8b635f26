// Shared helper for the behaviour tests: runs a preset once per process and caches its metrics
// and the window samples the behaviour checks look at.
#pragma once

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

namespace heavelab::test {

struct WindowPoint {
    double t, bitLoad, stroke, strokeRate;
};

struct PresetRun {
    MetricList metrics;
    std::vector<WindowPoint> window;  // metric window samples
    double m(const std::string& name) const { return metricValue(metrics, name); }
};

inline PresetRun runPreset(const Params& p) {
    struct Sink : SampleSink {
        MetricsRecorder rec;
        MetricWindow win;
        std::vector<WindowPoint> pts;
        explicit Sink(const Params& pp) : rec(pp), win(metricWindow(pp)) {}
        void onSample(const Sample& s) override {
            rec.onSample(s);
            const long k = std::lround(s.t / 0.005);
            if (k >= win.k0 && k < win.k1)
                pts.push_back({s.t, s.s.bitLoad, s.s.stroke, s.x[kX8CompVel] - s.x[kX2HeaveVel]});
        }
    } sink(p);
    runToEnd(p, sink);
    return {sink.rec.metrics(), std::move(sink.pts)};
}

inline const PresetRun& presetRun(const std::string& id) {
    static std::map<std::string, PresetRun> cache;
    auto it = cache.find(id);
    if (it == cache.end()) it = cache.emplace(id, runPreset(presetById(id).params)).first;
    return it->second;
}

}  // namespace heavelab::test
