// One study case: Simulation + MetricsRecorder to t_end, as `heavelab-cli run` does it (metric
// window and metrics); failures become the case's error text.
#include "model/study/case_run.h"

#include <chrono>
#include <exception>

#include "model/run/simulation.h"

namespace heavelab::study {

CaseResult runCase(const Params& p, const std::vector<ScenarioEvent>& events) {
    using Clock = std::chrono::steady_clock;
    const auto t0 = Clock::now();
    CaseResult r;
    try {
        if (!events.empty()) validateEvents(p, events);
        Simulation sim(p);
        if (!events.empty()) sim.setEventSchedule(EventSchedule(events));
        MetricsRecorder recorder(p);
        sim.advanceTo(p[P::t_end], recorder);
        r.metrics = recorder.metrics();
    } catch (const SimulationError& e) {
        r.error = "simulation failed at t = " + formatValue(e.time()) + " s: " + e.what();
        r.solverFailure = true;
    } catch (const std::exception& e) {
        r.error = e.what();
    }
    r.wallSeconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
}

}  // namespace heavelab::study
