// Console actions as trainee events (the rules in console_actions.h).
#include "model/training/console_actions.h"

#include <cmath>
#include <stdexcept>

#include "model/physics/feedforward.h"
#include "model/physics/model_setup.h"
#include "model/training/wob_setpoint.h"

namespace heavelab {

Params pendingParams(Params p, const std::vector<ScenarioEvent>& pending, double t) {
    for (const ScenarioEvent& e : pending)
        if (e.t > t) p = applyEvent(p, e);
    return p;
}

ScenarioEvent consoleActionEvent(const Params& p, const ConsoleAction& action, double t) {
    ScenarioEvent e;
    e.t = t;
    e.by = EventSource::kTrainee;
    switch (action.kind) {
        case ConsoleActionKind::kSetWobSetpoint: {
            const ModelConstants c = buildModelConstants(p);
            if (c.active) e.set = {{P::y_ref_offset, trimForWob(p, c, action.value)}};
            else e.set = {{P::p0, pressureForWob(p, c, action.value)}};
            // kN with one decimal
            e.label = "trainee: WOB setpoint " + formatValue(std::round(action.value * 10e-3) / 10.0) + " kN";
            break;
        }
        case ConsoleActionKind::kSetActive: {
            const bool on = action.value != 0.0;
            const ModelConstants c = buildModelConstants(p);
            e.set = {{P::active_on, on ? 1.0 : 0.0}};
            // the switch keeps the static stroke and bit load (wob_setpoint.h)
            if (on && !c.active) {
                const double hold = heldStrokeOnEngage(p, c);
                if (hold != p[P::stroke_hold]) e.set.emplace_back(P::stroke_hold, hold);
            }
            if (!on && c.active) {
                const double p0 = takeOverPressure(p, c);
                if (p0 != c.p0) e.set.emplace_back(P::p0, p0);
            }
            e.label = on ? "trainee: active compensation on" : "trainee: active compensation off";
            break;
        }
        case ConsoleActionKind::kRetune: {
            const FeedForwardGains g = designFeedForward(p);
            e.set = {{P::ks2, g.ks2}, {P::ks3, g.ks3}};
            e.label = "trainee: retune feed-forward";
            break;
        }
    }
    return e;
}

void requireContinuesRun(const Params& p, const ScenarioEvent& e) {
    Params next = applyEvent(p, e);
    next.validate();
    // t_end plays no part in the balance or the output grid: p as given is enough
    if (editRestartsRun(p, buildModelConstants(p), next, buildModelConstants(next)))
        throw std::invalid_argument("it would move the static balance");
}

}  // namespace heavelab
