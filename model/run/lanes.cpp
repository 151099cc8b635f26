#include "model/run/lanes.h"

namespace heavelab {

bool sharedWithLaneA(const ParamSpec& s) {
    // the vessel is the lane's: two vessels on one sea is a comparison worth making
    return (s.group == ParamGroup::kHeave && s.id != P::vessel) ||
           s.group == ParamGroup::kMetrics || s.group == ParamGroup::kRun || s.id == P::dt_out;
}

Params onTheSeaOf(const Params& lane, const Params& laneA) {
    Params p = lane;
    for (const ParamSpec& s : paramTable()) {
        if (!sharedWithLaneA(s)) continue;
        if (laneA.isSet(s.id) || !s.derivable) p.setRaw(s.id, laneA[s.id]);
        else p.unset(s.id);
    }
    p.copyHeaveFileOf(laneA);  // a measured heave is the sea's
    return p;
}

Params runStartBesideA(const Params& live, const Params& start, const Params& laneA,
                       const std::vector<ScenarioEvent>& eventsOfA) {
    Params p = onTheSeaOf(live, laneA);
    const Params from = onTheSeaOf(start, laneA);
    for (const ScenarioEvent& e : eventsOfA)
        for (const auto& kv : e.set) {
            if (from.isSet(kv.first) || !paramSpec(kv.first).derivable)
                p.setRaw(kv.first, from[kv.first]);
            else
                p.unset(kv.first);
        }
    return p;
}

}  // namespace heavelab
