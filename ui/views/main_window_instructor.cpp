// MainWindow, the instructor station part (issue 10): the "Instructor" and "Event log" docks
// and the "Exercises" menu, and how their requests reach the document and the controller.
//  * The timeline lives in the ScenarioDocument (saved as schema v2 "events"); every edit goes
//    to the worker as a new schedule: future events follow it at once, applied ones stay in
//    the run, Reset replays the whole timeline (sim_worker.h).
//  * Trigger now: the fault's event computed on lane A's parameters in force, applied by the
//    worker at its current sample time to every lane; not part of the document (Reset undoes it).
//  * Freeze = pause of the simulation clock; the trainee's controls stay live.
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>
#include <QStatusBar>

#include <algorithm>
#include <exception>

#include "ui/session/messages.h"
#include "ui/session/sim_controller.h"
#include "ui/views/event_log_panel.h"
#include "ui/views/instructor_panel.h"
#include "ui/views/kpi_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "ui/views/wheel_guard.h"

namespace heavelab::ui {

void MainWindow::buildInstructor() {
    instructor_ = new InstructorPanel;
    // scrolls rather than forcing its height on the window (1024x700 must fit)
    auto* scroll = new QScrollArea;
    scroll->setObjectName(QStringLiteral("instructorScroll"));
    scroll->setWidget(instructor_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* id = new QDockWidget(tr("Instructor"), this);
    id->setObjectName(QStringLiteral("instructorDock"));
    id->setWidget(scroll);
    addDockWidget(Qt::RightDockWidgetArea, id);
    WheelGuard::protect(instructor_, nullptr);

    eventLog_ = new EventLogPanel;
    auto* ld = new QDockWidget(tr("Event log"), this);
    ld->setObjectName(QStringLiteral("eventLogDock"));
    ld->setWidget(eventLog_);
    addDockWidget(Qt::RightDockWidgetArea, ld);
    eventLog_->setStores({&controller_->runStore()});

    // beside the parameters and the KPIs, as tabs: the charts keep their width
    if (auto* pd = findChild<QDockWidget*>(QStringLiteral("parametersDock"))) tabifyDockWidget(pd, id);
    if (auto* kd = findChild<QDockWidget*>(QStringLiteral("kpiDock"))) tabifyDockWidget(kd, ld);
    if (auto* pd = findChild<QDockWidget*>(QStringLiteral("parametersDock"))) pd->raise();
    if (auto* kd = findChild<QDockWidget*>(QStringLiteral("kpiDock"))) kd->raise();
    if (auto* view = menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"))) {
        view->addAction(id->toggleViewAction());
        view->addAction(ld->toggleViewAction());
    }

    // Exercises menu, before Help
    auto* ex = new QMenu(tr("E&xercises"), this);
    ex->setObjectName(QStringLiteral("exercisesMenu"));
    ex->setToolTipsVisible(true);
    for (const Scenario& s : exercises()) {
        QAction* a = ex->addAction(qstr(s.title));
        a->setToolTip(qstr(s.description));
        a->setStatusTip(qstr(s.description));
        const QString sid = qstr(s.id);
        connect(a, &QAction::triggered, this, [this, sid] {
            if (mayDiscardEdits(tr("load exercise %1").arg(sid))) loadExercise(sid);
        });
    }
    if (auto* help = menuBar()->findChild<QMenu*>(QStringLiteral("helpMenu")))
        menuBar()->insertMenu(help->menuAction(), ex);
    else
        menuBar()->addMenu(ex);

    connect(instructor_, &InstructorPanel::freezeRequested, this, &MainWindow::freeze);
    connect(instructor_, &InstructorPanel::triggerRequested, this,
            [this](FaultId f, double size) { triggerFault(f, size); });
    connect(instructor_, &InstructorPanel::addRequested, this,
            [this](FaultId f, double size, double t) { addFaultToExercise(f, size, t); });
    connect(instructor_, &InstructorPanel::timelineEdited, this,
            [this](const std::vector<ScenarioEvent>& events) { setTimeline(events); });
    connect(instructor_, &InstructorPanel::snapshotRequested, this, &MainWindow::takeSnapshot);
    connect(instructor_, &InstructorPanel::backtrackRequested, this, &MainWindow::backtrack);
    connect(eventLog_, &EventLogPanel::timeActivated, this, &MainWindow::showTimeInCharts);
    connect(controller_.get(), &SimController::snapshotsChanged, this,
            [this] { instructor_->setSnapshots(controller_->snapshots()); });
    connect(controller_.get(), &SimController::statusChanged, this, [this](const RunStatus& st) {
        instructor_->setFrozen(st.state != RunState::kRunning);
        instructor_->setSimTime(st.simTime);
    });
    instructor_->setEvents(document_.events());
}

bool MainWindow::loadExercise(const QString& id) {
    try {
        document_.setPreset(exerciseById(id.toStdString()));
    } catch (const std::exception& e) {
        showError(tr("Unknown exercise"), shortMessage(e.what()));
        return false;
    }
    controller_->setConsoleScenario(document_.base());
    controller_->loadScenario(document_.params(), document_.events());
    instructor_->setEvents(document_.events());
    kpi_->clear();
    updateTitle();
    showInfo(tr("Exercise %1 loaded (%2 events): %3")
                 .arg(id)
                 .arg(document_.events().size())
                 .arg(qstr(document_.base().description)));
    return true;
}

bool MainWindow::triggerFault(FaultId fault, double size) {
    ScenarioEvent e;
    try {
        e = makeFaultEvent(fault, controller_->params(0), controller_->status().simTime, size);
    } catch (const std::exception& ex) {
        showError(tr("Trigger fault"), shortMessage(ex.what()));
        return false;
    }
    controller_->triggerNow(e);
    plot_->drawPromptly();
    return true;
}

bool MainWindow::addFaultToExercise(FaultId fault, double size, double t) {
    ScenarioEvent e;
    try {
        // sized on the scenario's start parameters: the timeline is a plan from t = 0
        e = makeFaultEvent(fault, document_.params(), t, size);
    } catch (const std::exception& ex) {
        showError(tr("Add fault"), shortMessage(ex.what()));
        return false;
    }
    auto events = document_.events();
    events.push_back(e);
    return setTimeline(events);
}

bool MainWindow::setTimeline(const std::vector<ScenarioEvent>& events) {
    const std::vector<ScenarioEvent> sorted = EventSchedule(events).events();
    try {
        validateEvents(document_.params(), sorted);
    } catch (const std::exception& ex) {
        instructor_->setEvents(document_.events());  // the table shows the last good timeline
        showError(tr("Exercise timeline"), shortMessage(ex.what()));
        return false;
    }
    document_.setEvents(sorted);
    controller_->setEvents(document_.events());
    instructor_->setEvents(document_.events());
    updateTitle();
    showInfo(tr("Timeline: %1 events; future events of the run follow it, Reset replays it").arg(sorted.size()));
    return true;
}

void MainWindow::takeSnapshot(const QString& name) {
    controller_->takeSnapshot(name);
    showInfo(tr("Snapshot taken at t = %1 s").arg(controller_->status().simTime, 0, 'f', 2));
}

void MainWindow::backtrack(int snapshotId) {
    const auto& list = controller_->snapshots();
    const auto it = std::find_if(list.begin(), list.end(), [&](const SnapshotInfo& s) { return s.id == snapshotId; });
    if (it == list.end()) return;
    controller_->backtrack(snapshotId);
    showInfo(tr("Back to snapshot \u201c%1\u201d at t = %2 s; the run after it is discarded").arg(it->name).arg(it->t, 0, 'f', 2));
}

void MainWindow::freeze(bool frozen) {
    if (frozen) {
        controller_->pause();
        showInfo(tr("Frozen: the simulation clock stops; the trainee's controls stay live"));
    } else {
        controller_->start();
    }
}

void MainWindow::showTimeInCharts(double t) {
    const double span = std::max(PlotPanel::kMinViewSpan, plot_->viewEnd() - plot_->viewStart());
    plot_->setView(std::max(0.0, t - 0.5 * span), std::max(0.0, t - 0.5 * span) + span);
    plot_->setCursorTime(t);
}

}  // namespace heavelab::ui
