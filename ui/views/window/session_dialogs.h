// The training station's dialogs: the briefing and who runs the exercise (trainee name or ID,
// instructor), shown when an exercise is loaded in an interactive window; and Compare sessions, two saved sessions
// of one exercise side by side in three tables (score by rule, event times, reaction times).
// Thread: UI thread.
#pragma once

#include <QString>

#include "model/io/scenario.h"
#include "ui/session/session_compare.h"

class QDialog;
class QWidget;

namespace heavelab::ui {

// The exercise's briefing: its objective (the description) and what is scored ("Watch: bit load
// within ±10 kN of the setpoint, ..."), from the scenario's scoring section. Empty without one.
struct Briefing {
    QString objective, watch;
    bool empty() const { return objective.isEmpty() && watch.isEmpty(); }
};
Briefing exerciseBriefing(const Scenario& s);

// Modal: the briefing, then the names; people is changed only on OK. Returns whether OK was
// pressed.
bool askSessionPeople(QWidget* parent, const Scenario& exercise, SessionPeople& people);

// Non-modal, deleted on close. nameA/nameB: the session files' names (the column heads).
// Object names: "compareSessionsDialog", tables "compareScore", "compareEvents",
// "compareReactions" (columns: what, A, B).
QDialog* showSessionComparison(QWidget* parent, const SessionComparison& c, const QString& nameA,
                               const QString& nameB);

}  // namespace heavelab::ui
