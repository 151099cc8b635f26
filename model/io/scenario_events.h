// The "events" array of scenario schema version 2 (events.h):
//   "events": [ {"t": 150.0, "set": {"active_on": false}, "label": "actuator failure",
//                "by": "trainee"}, ... ]
// "label" and "by" are optional ("by" defaults to the instructor).
#pragma once

#include <string>
#include <vector>

#include "model/io/scenario_json.h"
#include "model/run/events.h"

namespace heavelab::scenario_io {

// Values are read as in the model and heave sections, on top of base; keys of other sections,
// null and unknown keys are refused with the event's index named.
std::vector<ScenarioEvent> readEvents(const Json& arr, const Params& base,
                                      const std::string& source);
Json eventsToJson(const std::vector<ScenarioEvent>& events);

}  // namespace heavelab::scenario_io
