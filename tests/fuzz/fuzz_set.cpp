// libFuzzer target: `--set key=value` parsing and validation plus a 2 s simulation. Input: first
// line a preset id (unknown ids fall back to A1), then key=value lines applied with
// Params::setFromString as the CLI does. Refusals (std::invalid_argument, BalanceError) and
// solver failures (SimulationError) are fine; a run that completes must end with finite states,
// finite signals and finite metrics.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

namespace {

[[noreturn]] void broken(const char* what, double v) {
    std::fprintf(stderr, "fuzz_set: %s is not finite (%g)\n", what, v);
    std::abort();
}

class CheckingSink : public heavelab::SampleSink {
  public:
    explicit CheckingSink(heavelab::SampleSink& inner) : inner_(inner) {}
    void onSample(const heavelab::Sample& s) override {
        for (double v : s.x)
            if (!std::isfinite(v)) broken("a state", v);
        const heavelab::Signals& g = s.s;
        for (double v : {g.bitLoad, g.bitPos, g.bitVel, g.ropeLoad, g.stroke, g.actForce,
                         g.hookLoad, g.lowerTension, g.subZ, g.subForce, g.airForce, g.airPressure,
                         g.heave, g.comp, g.block, g.upper, g.lower, g.sub})
            if (!std::isfinite(v)) broken("a signal", v);
        inner_.onSample(s);
    }

  private:
    heavelab::SampleSink& inner_;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace heavelab;
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    std::size_t pos = text.find('\n');
    const std::string_view id = text.substr(0, pos);
    Params p;
    try {
        p = presetById(id).params;
    } catch (const std::invalid_argument&) {
        p = presetById("A1").params;
    }
    try {
        while (pos != std::string_view::npos) {
            const std::size_t start = pos + 1;
            pos = text.find('\n', start);
            const std::string_view line = text.substr(
                start, pos == std::string_view::npos ? std::string_view::npos : pos - start);
            const std::size_t eq = line.find('=');
            if (eq == std::string_view::npos || eq == 0) continue;  // the CLI refuses these
            p.setFromString(line.substr(0, eq), line.substr(eq + 1));
        }
        p.set(P::t_end, 2.0);  // every input gets the same short run
        p.validate();
    } catch (const std::invalid_argument&) {
        return 0;
    }
    try {
        Simulation sim(p);
        MetricsRecorder rec(p);
        CheckingSink sink(rec);
        sim.advanceTo(p[P::t_end], sink);
        if (rec.windowEmpty()) return 0;  // null metrics by design
        for (const auto& [name, v] : rec.metrics())
            if (!std::isfinite(v)) broken(name.c_str(), v);
    } catch (const SimulationError&) {
        return 0;  // a solver failure is reported, not a crash
    } catch (const std::invalid_argument&) {
        return 0;  // balance impossible, metric window too long
    }
    return 0;
}
