// The training station's dialogs: who runs the exercise (trainee name or ID, instructor), asked
// when an exercise is loaded in an interactive window; and Compare sessions, two saved sessions
// of one exercise side by side in three tables (score by rule, event times, reaction times).
// Thread: UI thread.
#pragma once

#include <QString>

#include "ui/session/session_compare.h"

class QDialog;
class QWidget;

namespace heavelab::ui {

// Modal; people is changed only on OK. Returns whether OK was pressed.
bool askSessionPeople(QWidget* parent, const QString& exercise, SessionPeople& people);

// Non-modal, deleted on close. nameA/nameB: the session files' names (the column heads).
// Object names: "compareSessionsDialog", tables "compareScore", "compareEvents",
// "compareReactions" (columns: what, A, B).
QDialog* showSessionComparison(QWidget* parent, const SessionComparison& c, const QString& nameA,
                               const QString& nameB);

}  // namespace heavelab::ui
