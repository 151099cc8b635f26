#include "model/run/lanes.h"

namespace heavelab {

bool sharedWithLaneA(const ParamSpec& s) {
    return s.group == ParamGroup::kHeave || s.group == ParamGroup::kMetrics ||
           s.group == ParamGroup::kRun || s.id == P::dt_out;
}

Params onTheSeaOf(const Params& lane, const Params& laneA) {
    Params p = lane;
    for (const ParamSpec& s : paramTable()) {
        if (!sharedWithLaneA(s)) continue;
        if (laneA.isSet(s.id) || !s.derivable) p.setRaw(s.id, laneA[s.id]);
        else p.unset(s.id);
    }
    return p;
}

}  // namespace heavelab
