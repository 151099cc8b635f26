// Live parameter edits: the pure plan and its application to the lanes (edit_applier.h).
#include "ui/session/edit_applier.h"

#include <algorithm>
#include <exception>

#include "model/run/lanes.h"
#include "ui/session/console_session.h"
#include "ui/session/lane_set.h"
#include "ui/session/messages.h"

namespace heavelab::ui {

bool EditPlan::any() const {
    return std::any_of(lanes.begin(), lanes.end(), [](const LaneEdits& l) { return l.touched(); });
}

EditPlan planEdits(const std::vector<ParamEdit>& edits, const std::vector<Params>& params,
                   const std::vector<Params>& bases) {
    EditPlan plan;
    const std::size_t n = params.size();
    for (std::size_t i = 0; i < n; ++i) plan.lanes.push_back({params[i], bases[i], {}, {}});
    QString refused;
    for (const ParamEdit& e : edits) {
        if (e.lane < 0 || e.lane >= static_cast<int>(n)) continue;
        const bool shared = sharedWithLaneA(paramSpec(e.id));
        try {
            for (std::size_t i = 0; i < n; ++i) {
                if (!shared && static_cast<int>(i) != e.lane) continue;
                LaneEdits& l = plan.lanes[i];
                l.next.set(e.id, e.value);  // range-checked: throws before anything changes
                l.nextBase.set(e.id, e.value);
                l.keys << qstr(paramSpec(e.id).key);
                l.set.emplace_back(e.id, e.value);
            }
        } catch (const std::exception& ex) {
            refused += shortMessage(ex.what()) + QLatin1Char('\n');
        }
    }
    plan.refused = refused.trimmed();
    return plan;
}

namespace {

// The report when no edit reached any lane (lane = the first edit's).
ParamsReport nothingApplied(const std::vector<ParamEdit>& edits, const EditPlan& plan, const LaneSet& lanes, double t) {
    const int lane = edits.front().lane;
    const Params& p = lanes[static_cast<std::size_t>(std::clamp(lane, 0, lanes.count() - 1))].params;
    return paramsReport(lane, EditEffect::kNone, {}, p, plan.refused, t);
}

// A failed run: every lane's edits that validate become its params and base (effect none).
void keepForReset(const EditPlan& plan, LaneSet& lanes, double t, EditResult& out) {
    for (std::size_t i = 0; i < lanes.size(); ++i) {
        const LaneEdits& e = plan.lanes[i];
        if (!e.touched()) continue;
        const int lane = static_cast<int>(i);
        try {
            e.next.validate();
        } catch (const std::exception& ex) {
            out.before.push_back(
                {false, paramsReport(lane, EditEffect::kNone, e.keys, lanes[i].params, shortMessage(ex.what()), t)});
            continue;
        }
        lanes[i].params = e.next;
        lanes[i].base = e.nextBase;
        out.before.push_back(
            {true, paramsReport(lane, EditEffect::kNone, e.keys, e.next, plan.refused, t, &e.nextBase)});
    }
}

// Each touched lane's plan to its model; a lane whose model refuses loses its keys in plan (so
// nothing more is recorded or reported for it as applied). Returns each lane's effect.
std::vector<EditEffect> applyToModels(EditPlan& plan, LaneSet& lanes, double t, EditResult& out) {
    std::vector<EditEffect> effects(lanes.size(), EditEffect::kNone);
    for (std::size_t i = 0; i < lanes.size(); ++i) {
        LaneEdits& e = plan.lanes[i];
        if (!e.touched()) continue;
        Lane& l = lanes[i];
        try {
            effects[i] = l.sim->setParams(runParams(e.next));
        } catch (const std::exception& ex) {
            const QString why = QStringLiteral("%1 not applied: %2")
                                    .arg(e.keys.join(QStringLiteral(", ")), shortMessage(ex.what()));
            out.before.push_back({false, paramsReport(static_cast<int>(i), EditEffect::kNone, e.keys, l.params, why, t)});
            e.keys.clear();
            continue;
        }
        l.params = e.next;
        l.base = e.nextBase;
        out.restart = out.restart || effects[i] == EditEffect::kRestarted;
    }
    return effects;
}

// Continued edits into recipes, lane A's session log and the markers, at sample time t.
void recordContinued(const EditPlan& plan, LaneSet& lanes, ConsoleSession& console, double t) {
    for (std::size_t i = 0; i < lanes.size(); ++i) {
        const LaneEdits& e = plan.lanes[i];
        if (!e.touched()) continue;
        Lane& l = lanes[i];
        l.recipe.edits.push_back({l.sim->sampleIndex(), runParams(l.params)});
        if (l.index == 0) {
            SessionEdit se{t, {}};
            for (const QString& k : e.keys) se.keys.push_back(k.toStdString());
            console.addEdit(std::move(se));
        }
        const QString lane = lanes.size() > 1 ? laneName(l.index) + QStringLiteral(": ") : QString();
        const QString what = lane + e.keys.join(QStringLiteral(", "));
        l.mark(Marker{t, 0.0, MarkerKind::kEdit, what, keyValues(e.set)});
    }
}

}  // namespace

EditResult applyEdits(const std::vector<ParamEdit>& edits, LaneSet& lanes, ConsoleSession& console, bool failed,
                      double t) {
    std::vector<Params> params, bases;
    for (const auto& l : lanes) {
        params.push_back(l->params);
        bases.push_back(l->base);
    }
    EditPlan plan = planEdits(edits, params, bases);
    EditResult out;
    if (!plan.any()) {
        out.before.push_back({false, nothingApplied(edits, plan, lanes, t)});
        return out;
    }
    if (failed) {
        keepForReset(plan, lanes, t, out);
        return out;
    }
    out.toModels = true;
    const std::vector<EditEffect> effects = applyToModels(plan, lanes, t, out);
    // after a restart the lanes start again from t = 0; the plan's edits are in their base
    if (!out.restart) recordContinued(plan, lanes, console, t);
    for (std::size_t i = 0; i < lanes.size(); ++i) {
        const LaneEdits& e = plan.lanes[i];
        if (!e.touched()) continue;
        const EditEffect effect = out.restart ? EditEffect::kRestarted : effects[i];
        out.applied.push_back(
            paramsReport(static_cast<int>(i), effect, e.keys, {}, plan.refused, out.restart ? 0.0 : t));
    }
    return out;
}

std::vector<ParamsReport> appliedReports(const EditResult& result, const LaneSet& lanes) {
    std::vector<ParamsReport> reports = result.applied;
    for (ParamsReport& r : reports) {
        const Lane& l = lanes[static_cast<std::size_t>(r.lane)];
        r.params = l.params;
        r.base = l.base;
    }
    return reports;
}

}  // namespace heavelab::ui
