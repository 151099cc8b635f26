// Timed events of an exercise (scenario schema version 2): at time t (s) a set of
// parameter keys takes new values, with the rules of a live edit (Simulation::setParams):
//
//   x(t+) = x(t-)  (the state is continuous; CVODE is stopped exactly at t with CVodeSetStopTime
//                   and re-initialised there, so no step straddles the change)
//   p(t+) = p(t-) with the event's keys replaced; the actuator chain switched on/off as a
//           live edit does (engageBumpless / zeroed states), heave keys cross-fade over a period.
//
// Only keys whose change continues the run are allowed: an event may not move the static
// balance (D_sea, D_drill, W_bit, masses, sub_on, ...), nor change dt_out, heave_ramp or t_end,
// since a restart at t = 0 has no meaning at time t. Such events are refused when the scenario is
// loaded (validateEvents), with a one-line message naming the event and the key.
// Events at equal times apply in file order; events are sorted by t (stable) on load.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "model/physics/model_setup.h"
#include "model/physics/params.h"

namespace heavelab {

// Who made an event: the exercise / instructor (faults, sea changes) or the trainee (an action
// the driller took: scenario files mark it "by": "trainee"; scoring.h measures reactions with
// them). The model applies both alike.
enum class EventSource { kInstructor, kTrainee };

struct ScenarioEvent {
    double t = 0;                               // s, in [0, t_end]
    std::vector<std::pair<P, double>> set;      // keys and values as in the model section
    std::string label;                          // optional, for the instructor and the debrief
    EventSource by{};                           // kInstructor unless the file says "trainee"

    bool operator==(const ScenarioEvent& o) const = default;
};

// True if an edit from (a, ca) to (b, cb) moves the static balance or the output grid and so
// restarts the run at t = 0 (the rule of Simulation::setParams, shared with validateEvents).
bool editRestartsRun(const Params& a, const ModelConstants& ca, const Params& b,
                     const ModelConstants& cb);

// Params with the event's keys applied (each value range-checked; throws std::invalid_argument).
Params applyEvent(const Params& p, const ScenarioEvent& e);

// Checks a whole schedule against the start parameters: t within [0, t_end], events sorted, and
// each event, applied on top of the previous ones, validates and continues the run (no
// re-balance). Throws std::invalid_argument "event N (t = 150 s): ...".
void validateEvents(const Params& start, const std::vector<ScenarioEvent>& events);

// The events of one run in time order, with a cursor: the next event not yet applied.
class EventSchedule {
public:
    EventSchedule() = default;
    explicit EventSchedule(std::vector<ScenarioEvent> events);  // stable-sorted by t

    bool empty() const { return events_.empty(); }
    const std::vector<ScenarioEvent>& events() const { return events_; }
    // The next event not yet applied, or nullptr.
    const ScenarioEvent* next() const { return next_ < events_.size() ? &events_[next_] : nullptr; }
    void markApplied() { ++next_; }
    std::size_t appliedCount() const { return next_; }
    // Back to the first event (a run restarted at t = 0).
    void rewind() { next_ = 0; }

private:
    std::vector<ScenarioEvent> events_;
    std::size_t next_ = 0;
};

}  // namespace heavelab
