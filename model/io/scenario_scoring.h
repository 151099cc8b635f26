// The "scoring" section of scenario schema version 2 (scoring.h):
//   "scoring": { "from_s": 60, "wob_setpoint_N": 60000,
//                "rules": { "wob_band": {"weight": 1, "limit": 5000}, ... },
//                "reactions": [ {"fault": "actuator failure", "action": {"key": "active_on",
//                                "equals": true}, "within_s": 30, "weight": 1}, ... ] }
#pragma once

#include <string>

#include "model/io/scenario_json.h"
#include "model/io/scenario.h"
#include "model/training/scoring.h"

namespace heavelab::scenario_io {

// Unknown keys, rules and out-of-range numbers are refused with the key named.
ScoringConfig readScoring(const Json& j, const std::string& source);
Json scoringToJson(const ScoringConfig& cfg);
// See checkScenarioScoring (scenario.h).
void checkScoring(const Scenario& sc, const std::string& source);

}  // namespace heavelab::scenario_io
