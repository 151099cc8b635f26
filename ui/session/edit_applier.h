// Live parameter edits drained from the mailbox, in two steps:
//
//  1. planEdits (pure): each edit on top of every lane it reaches — a key shared with lane A (the
//     sea) reaches every lane, any other key only its own lane — giving each lane's next params
//     (events included) and next base (without events), the keys and values it got, and the
//     one-line reasons of the edits refused by the parameter ranges.
//  2. applying the plan to the models: each touched lane's Simulation::setParams decides whether
//     the edit continues the run or re-balances it; any re-balance restarts every lane at t = 0
//     (lockstep on the same sea, done by the worker), otherwise each continued edit joins the
//     lane's run recipe (the CSV export replays it), lane A's session log, and the charts as an
//     edit marker at the time it was applied.
// A failed run cannot continue: its edits that validate are kept for the Reset.
// Thread: the worker's.
#pragma once

#include <QString>
#include <QStringList>

#include <utility>
#include <vector>

#include "model/physics/params.h"
#include "ui/session/edit_mailbox.h"
#include "ui/session/session_types.h"

namespace heavelab::ui {

class ConsoleSession;
class LaneSet;

struct LaneEdits {
    Params next;      // the lane's params with the edits
    Params nextBase;  // the lane's base with the edits
    QStringList keys;                       // the keys that reached the lane, in order
    std::vector<std::pair<P, double>> set;  // and their values
    bool touched() const { return !keys.isEmpty(); }
};

struct EditPlan {
    std::vector<LaneEdits> lanes;  // one per lane
    QString refused;               // one line per refused edit
    bool any() const;              // some lane got a key
};

// edits on top of params[i] / bases[i] (one per lane); edits for lanes that do not exist are
// ignored.
EditPlan planEdits(const std::vector<ParamEdit>& edits, const std::vector<Params>& params,
                   const std::vector<Params>& bases);

// A report to the UI: applied (deliverParamsApplied) or not (deliverParamsRejected).
struct EditReport {
    bool applied = false;
    ParamsReport report;
};

struct EditResult {
    std::vector<EditReport> before;  // to the UI at once (refusals; a failed run's outcome)
    bool toModels = false;           // the edits went to the models (the worker follows up)
    bool restart = false;            // ... and re-balanced: every lane restarts at t = 0 from base
    std::vector<ParamsReport> applied;  // lane, effect, keys, message, t of each lane applied
};

// Applies edits (drained from the mailbox, at sample time t) to the lanes: each touched lane's
// model decides whether its edits continue the run; continued edits join the lane's run recipe
// (the CSV export replays it), lane A's session log and the charts (an edit marker at t). With
// failed set, a failed run: the edits that validate become params and base, for the Reset.
EditResult applyEdits(const std::vector<ParamEdit>& edits, LaneSet& lanes, ConsoleSession& console, bool failed,
                      double t);
// The applied lanes' reports, with the parameters the lanes have now: built once the restart
// (if any) is done, so they show what the new run starts with.
std::vector<ParamsReport> appliedReports(const EditResult& result, const LaneSet& lanes);

}  // namespace heavelab::ui
