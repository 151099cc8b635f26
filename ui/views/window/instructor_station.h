// InstructorStation: the "Instructor" and "Event log" docks and the "Exercises" menu, and how
// their requests reach lane A's document and the controller.
//  * The timeline lives in the ScenarioDocument (saved as schema v2 "events"); every edit goes
//    to the worker as a new schedule: future events follow it at once, applied ones stay in
//    the run, Reset replays the whole timeline (sim_worker.h).
//  * Trigger now: the fault's event computed on lane A's parameters in force, applied by the
//    worker at its current sample time to every lane; not part of the document (Reset undoes it).
//  * Freeze = pause of the simulation clock; the trainee's controls stay live.
// Thread: UI thread only.
#pragma once

#include <QObject>
#include <QString>

#include <vector>

#include "model/io/scenario.h"
#include "model/training/faults.h"

class QMenu;

namespace heavelab::ui {

class EventLogPanel;
class InstructorPanel;
class MainWindow;

class InstructorStation : public QObject {
    Q_OBJECT
  public:
    // Docks beside the parameters and KPI docks; the View menu gets their toggles; the
    // Exercises menu goes before `before` (the Help menu).
    InstructorStation(MainWindow& window, QMenu& view, QMenu* before);

    InstructorPanel* panel() const { return panel_; }
    EventLogPanel* eventLog() const { return eventLog_; }

    // Each returns false (and reports the error through the window) if refused.
    bool loadExercise(const QString& id);  // resources/exercises
    bool triggerFault(FaultId fault, double size);
    // The fault's repair now: its keys back to the scenario's start values (faults.h).
    bool repairFault(FaultId fault);
    bool addFaultToExercise(FaultId fault, double size, double t);
    // A new timeline for the document (marks it modified) and the run (future events follow).
    bool setTimeline(const std::vector<ScenarioEvent>& events);
    void takeSnapshot(const QString& name);
    void backtrack(int snapshotId);
    void freeze(bool frozen);  // pause / resume the simulation clock
    void showTimeInCharts(double t);

  private:
    MainWindow& window_;
    InstructorPanel* panel_ = nullptr;
    EventLogPanel* eventLog_ = nullptr;
};

}  // namespace heavelab::ui
