// Comparison lanes on the same sea: every lane takes from lane A the keys that define the sea
// and the measurement — the heave input (the heave section, including its seed), the run
// length t_end, the metric window t_win0 / f_hf and the output interval dt_out (so the lanes
// are sampled on one grid and compare sample by sample). Used by `heavelab-cli compare` and the
// GUI's lanes alike. Lane A's timed events reach every lane: each lane runs them, from its own
// start parameters on lane A's sea.
#pragma once

#include <vector>

#include "model/physics/params.h"
#include "model/run/events.h"

namespace heavelab {

bool sharedWithLaneA(const ParamSpec& spec);
// lane's own parameters with lane A's shared keys.
Params onTheSeaOf(const Params& lane, const Params& laneA);
// What a lane beside A starts a run from, with lane A's events to run again at their times:
// `live` (the lane's parameters now, edits included) on lane A's sea, with each key that one of
// `eventsOfA` sets back at its value in onTheSeaOf(start, laneA), `start` being the lane's own
// start parameters. With live = start it is onTheSeaOf(start, laneA).
Params runStartBesideA(const Params& live, const Params& start, const Params& laneA,
                       const std::vector<ScenarioEvent>& eventsOfA);

}  // namespace heavelab
