// Comparison lanes on the same sea: every lane takes from lane A the keys that define the sea
// and the measurement — the heave input (the heave section, including its seed), the run
// length t_end, the metric window t_win0 / f_hf and the output interval dt_out (so the lanes
// are sampled on one grid and compare sample by sample). Used by `heavelab-cli compare` and the
// GUI's lanes alike.
#pragma once

#include "model/physics/params.h"

namespace heavelab {

bool sharedWithLaneA(const ParamSpec& spec);
// lane's own parameters with lane A's shared keys.
Params onTheSeaOf(const Params& lane, const Params& laneA);

}  // namespace heavelab
