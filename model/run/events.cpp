// Timed events: applying an event's keys, the restart rule of live edits, and the checks of a
// whole schedule (see events.h for the rules).
#include "model/run/events.h"

#include <algorithm>
#include <stdexcept>

namespace heavelab {

bool editRestartsRun(const Params& a, const ModelConstants& ca, const Params& b,
                     const ModelConstants& cb) {
    const Balance& x = ca.bal;
    const Balance& y = cb.bal;
    return x.x9 != y.x9 || x.x11 != y.x11 || x.x13 != y.x13 || x.x15 != y.x15 || cb.sub != ca.sub ||
           b[P::dt_out] != a[P::dt_out] || b[P::heave_ramp] != a[P::heave_ramp];
}

Params applyEvent(const Params& p, const ScenarioEvent& e) {
    Params q = p;
    for (const auto& [k, v] : e.set) q.set(k, v);  // range-checked, throws invalid_argument
    return q;
}

void validateEvents(const Params& start, const std::vector<ScenarioEvent>& events) {
    Params cur = start;
    ModelConstants cc = buildModelConstants(cur);
    const double tEnd = start[P::t_end];
    double tPrev = 0;
    for (std::size_t i = 0; i < events.size(); ++i) {
        const ScenarioEvent& e = events[i];
        const std::string who = "event " + std::to_string(i + 1) + " (t = " + formatValue(e.t) + " s)";
        if (!(e.t >= 0.0 && e.t <= tEnd))
            throw std::invalid_argument(who + ": t is outside the allowed range [0, t_end = " +
                                        formatValue(tEnd) + "] s");
        if (e.t < tPrev)
            throw std::invalid_argument(who + ": events must be in time order");
        tPrev = e.t;
        if (e.set.empty()) throw std::invalid_argument(who + ": \"set\" names no parameter");
        Params next;
        ModelConstants nc;
        try {
            next = applyEvent(cur, e);
            next.validate();
            nc = buildModelConstants(next);
        } catch (const std::invalid_argument& err) {
            throw std::invalid_argument(who + ": " + err.what());
        }
        if (editRestartsRun(cur, cc, next, nc)) {
            std::string keys;
            for (const auto& kv : e.set) keys += (keys.empty() ? "" : ", ") + std::string(paramSpec(kv.first).key);
            throw std::invalid_argument(who + ": setting " + keys +
                                        " moves the static balance and would restart the run at "
                                        "t = 0; an event may only change keys that continue the run");
        }
        cur = std::move(next);
        cc = std::move(nc);
    }
}

EventSchedule::EventSchedule(std::vector<ScenarioEvent> events) : events_(std::move(events)) {
    std::stable_sort(events_.begin(), events_.end(),
                     [](const ScenarioEvent& a, const ScenarioEvent& b) { return a.t < b.t; });
}

}  // namespace heavelab
