#include "ui/views/window/instructor_station.h"

#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QScrollArea>

#include <algorithm>
#include <exception>

#include "ui/session/messages.h"
#include "ui/session/scenario_session.h"
#include "ui/session/sim_controller.h"
#include "ui/views/event_log_panel.h"
#include "ui/views/instructor_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "ui/views/wheel_guard.h"

namespace heavelab::ui {
namespace {

QString eventCountText(std::size_t n) {
    return n == 1 ? QObject::tr("1 event") : QObject::tr("%1 events").arg(n);
}

}  // namespace

InstructorStation::InstructorStation(MainWindow& window, QMenu& view, QMenu* before)
    : QObject(&window), window_(window) {
    SimController& ctl = window_.controller();
    panel_ = new InstructorPanel;
    // scrolls rather than forcing its height on the window (1024x700 must fit)
    auto* scroll = new QScrollArea;
    scroll->setObjectName(QStringLiteral("instructorScroll"));
    scroll->setWidget(panel_);
    scroll->setWidgetResizable(true);
    scroll->setFrameShape(QFrame::NoFrame);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    auto* id = new QDockWidget(tr("Instructor"), &window_);
    id->setObjectName(QStringLiteral("instructorDock"));
    id->setWidget(scroll);
    window_.addDockWidget(Qt::RightDockWidgetArea, id);
    WheelGuard::protect(panel_, nullptr);
    panel_->installHotKeys(&window_);

    eventLog_ = new EventLogPanel;
    auto* ld = new QDockWidget(tr("Event log"), &window_);
    ld->setObjectName(QStringLiteral("eventLogDock"));
    ld->setWidget(eventLog_);
    window_.addDockWidget(Qt::RightDockWidgetArea, ld);
    eventLog_->setStores({&ctl.runStore()});

    // beside the parameters and the KPIs, as tabs: the charts keep their width
    auto* pd = window_.findChild<QDockWidget*>(QStringLiteral("parametersDock"));
    auto* kd = window_.findChild<QDockWidget*>(QStringLiteral("kpiDock"));
    if (pd != nullptr) window_.tabifyDockWidget(pd, id);
    if (kd != nullptr) window_.tabifyDockWidget(kd, ld);
    if (pd != nullptr) pd->raise();
    if (kd != nullptr) kd->raise();
    view.addAction(id->toggleViewAction());
    view.addAction(ld->toggleViewAction());

    auto* ex = new QMenu(tr("E&xercises"), &window_);
    ex->setObjectName(QStringLiteral("exercisesMenu"));
    ex->setToolTipsVisible(true);
    for (const Scenario& s : exercises()) {
        QAction* a = ex->addAction(qstr(s.title));
        a->setToolTip(qstr(s.description));
        a->setStatusTip(qstr(s.description));
        const QString sid = qstr(s.id);
        connect(a, &QAction::triggered, this, [this, sid] {
            if (window_.mayDiscardEdits(tr("load exercise %1").arg(sid))) window_.loadExercise(sid);
        });
    }
    if (before != nullptr)
        window_.menuBar()->insertMenu(before->menuAction(), ex);
    else
        window_.menuBar()->addMenu(ex);

    connect(panel_, &InstructorPanel::freezeRequested, this, &InstructorStation::freeze);
    connect(panel_, &InstructorPanel::triggerRequested, this,
            [this](FaultId f, double size) { triggerFault(f, size); });
    connect(panel_, &InstructorPanel::repairRequested, this, [this](FaultId f) { repairFault(f); });
    connect(panel_, &InstructorPanel::addRequested, this,
            [this](FaultId f, double size, double t) { addFaultToExercise(f, size, t); });
    connect(panel_, &InstructorPanel::timelineEdited, this,
            [this](const std::vector<ScenarioEvent>& events) { setTimeline(events); });
    connect(panel_, &InstructorPanel::snapshotRequested, this, &InstructorStation::takeSnapshot);
    connect(panel_, &InstructorPanel::backtrackRequested, this, &InstructorStation::backtrack);
    connect(eventLog_, &EventLogPanel::timeActivated, this, &InstructorStation::showTimeInCharts);
    connect(&ctl, &SimController::snapshotsChanged, this,
            [this] { panel_->setSnapshots(window_.controller().snapshots()); });
    connect(&ctl, &SimController::statusChanged, this, [this](const RunStatus& st) {
        panel_->setFrozen(st.state != RunState::kRunning);
        panel_->setSimTime(st.simTime, window_.document().params()[P::t_end]);
    });
    // every scenario load of lane A brings its timeline
    connect(&window_.session(), &ScenarioSession::loaded, this, [this](int lane) {
        if (lane == 0) panel_->setEvents(window_.document().events());
    });
    panel_->setEvents(window_.document().events());
}

bool InstructorStation::loadExercise(const QString& id) {
    Scenario s;
    try {
        s = exerciseById(id.toStdString());
    } catch (const std::exception& e) {
        window_.showError(tr("Unknown exercise"), shortMessage(e.what()));
        return false;
    }
    window_.session().load(0, s);
    window_.showInfo(tr("Exercise %1 loaded (%2): %3")
                         .arg(id)
                         .arg(eventCountText(window_.document().events().size()))
                         .arg(qstr(window_.document().base().description)));
    return true;
}

bool InstructorStation::triggerFault(FaultId fault, double size) {
    SimController& ctl = window_.controller();
    ScenarioEvent e;
    try {
        e = makeFaultEvent(fault, ctl.params(0), ctl.status().simTime, size);
    } catch (const std::exception& ex) {
        window_.showError(tr("Trigger fault"), shortMessage(ex.what()));
        return false;
    }
    ctl.triggerNow(e);
    window_.plotPanel()->drawPromptly();
    return true;
}

bool InstructorStation::repairFault(FaultId fault) {
    SimController& ctl = window_.controller();
    ScenarioEvent e;
    try {
        e = makeRepairEvent(fault, ctl.params(0), window_.document().params(), ctl.status().simTime);
    } catch (const std::exception& ex) {
        window_.showError(tr("Repair"), shortMessage(ex.what()));
        return false;
    }
    ctl.triggerNow(e);
    window_.showInfo(tr("%1 at t = %2 s").arg(qstr(e.label)).arg(ctl.status().simTime, 0, 'f', 2));
    window_.plotPanel()->drawPromptly();
    return true;
}

bool InstructorStation::addFaultToExercise(FaultId fault, double size, double t) {
    ScenarioEvent e;
    try {
        // sized on the scenario's start parameters: the timeline is a plan from t = 0
        e = makeFaultEvent(fault, window_.document().params(), t, size);
    } catch (const std::exception& ex) {
        window_.showError(tr("Add fault"), shortMessage(ex.what()));
        return false;
    }
    auto events = window_.document().events();
    events.push_back(e);
    return setTimeline(events);
}

bool InstructorStation::setTimeline(const std::vector<ScenarioEvent>& events) {
    ScenarioDocument& doc = window_.session().document();
    const std::vector<ScenarioEvent> sorted = EventSchedule(events).events();
    try {
        validateEvents(doc.params(), sorted);
    } catch (const std::exception& ex) {
        panel_->setEvents(doc.events());  // the table shows the last good timeline
        window_.showError(tr("Exercise timeline"), shortMessage(ex.what()));
        return false;
    }
    doc.setEvents(sorted);
    window_.controller().setEvents(doc.events());
    panel_->setEvents(doc.events());
    window_.updateTitle();
    window_.showInfo(tr("Timeline: %1; future events of the run follow it, Reset replays it")
                         .arg(eventCountText(sorted.size())));
    return true;
}

void InstructorStation::takeSnapshot(const QString& name) {
    window_.controller().takeSnapshot(name);
    window_.showInfo(
        tr("Snapshot taken at t = %1 s").arg(window_.controller().status().simTime, 0, 'f', 2));
}

void InstructorStation::backtrack(int snapshotId) {
    SimController& ctl = window_.controller();
    const auto& list = ctl.snapshots();
    const auto it = std::find_if(list.begin(), list.end(),
                                 [&](const SnapshotInfo& s) { return s.id == snapshotId; });
    if (it == list.end()) return;
    ctl.backtrack(snapshotId);
    window_.showInfo(
        tr("Back to snapshot \u201c%1\u201d at t = %2 s; the run after it is discarded")
            .arg(it->name)
            .arg(it->t, 0, 'f', 2));
}

void InstructorStation::freeze(bool frozen) {
    if (frozen) {
        window_.controller().pause();
        window_.showInfo(
            tr("Frozen: the simulation clock stops; the trainee's controls stay live"));
    } else {
        window_.controller().start();
    }
}

void InstructorStation::showTimeInCharts(double t) {
    PlotPanel* plot = window_.plotPanel();
    const double span = std::max(PlotPanel::kMinViewSpan, plot->viewEnd() - plot->viewStart());
    plot->setView(std::max(0.0, t - 0.5 * span), std::max(0.0, t - 0.5 * span) + span);
    plot->setCursorTime(t);
}

}  // namespace heavelab::ui
