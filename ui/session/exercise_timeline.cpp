// Scheduled events mirrored into the lanes, and "trigger now" (exercise_timeline.h).
#include "ui/session/exercise_timeline.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "ui/session/messages.h"

namespace heavelab::ui {

ParamsReport mirrorScheduledEvent(Lane& l, const ScenarioEvent& e, double t) {
    Params p = l.sim->params();
    p.setRaw(P::t_end, l.params[P::t_end]);
    l.params = p;
    l.mark(Marker{t, 0.0, MarkerKind::kEvent, eventLabel(e), keyValues(e.set)});
    return paramsReport(l.index, EditEffect::kContinued, keyNames(e.set), l.params, {}, t, &l.base);
}

double nextFreeEventTime(double now, double tEnd, const std::vector<ScenarioEvent>& events) {
    const auto taken = [&events](double t) {
        return std::any_of(events.begin(), events.end(), [t](const ScenarioEvent& e) { return std::abs(e.t - t) < 1.0; });
    };
    double t = std::ceil(std::max(0.0, now) + 10.0);
    while (t < tEnd && taken(t)) t += 1.0;
    return std::min(t, tEnd);
}

TriggerResult triggerOnLanes(LaneSet& lanes, ScenarioEvent e, double t) {
    TriggerResult out;
    e.t = t;
    std::vector<Params> next;
    try {
        for (const auto& l : lanes) {
            validateEvents(runParams(l->params), {e});  // keys that continue the run only
            next.push_back(applyEvent(l->params, e));
        }
    } catch (const std::exception& ex) {
        const QString why = QStringLiteral("%1 not triggered: %2").arg(eventLabel(e), shortMessage(ex.what()));
        out.refused = paramsReport(0, EditEffect::kNone, {}, lanes.a().params, why, t, &lanes.a().base);
        return out;
    }
    const QStringList keys = keyNames(e.set);
    for (std::size_t i = 0; i < lanes.size(); ++i) {
        Lane& l = lanes[i];
        try {
            l.sim->setParams(runParams(next[i]));  // continues (validated above)
        } catch (const std::exception& ex) {
            out.failure = LaneFailure{shortMessage(ex.what()), t};
            return out;
        }
        l.params = next[i];
        l.recipe.edits.push_back({l.sim->sampleIndex(), runParams(l.params)});
        l.mark(Marker{t, 0.0, MarkerKind::kEvent, eventLabel(e), keyValues(e.set)});
        out.applied.push_back(paramsReport(l.index, EditEffect::kContinued, keys, l.params, {}, t, &l.base));
    }
    return out;
}

}  // namespace heavelab::ui
