#include "ui/views/study/study_tabs.h"

#include <QTabWidget>

#include "ui/session/scenario_session.h"
#include "ui/views/main_window.h"
#include "ui/views/study/operability_view.h"
#include "ui/views/study/sweep_view.h"

namespace heavelab::ui {

StudyTabs addStudyTabs(MainWindow& w) {
    StudyTabs t;
    SweepView::Source ss;
    ss.baseScenario = [&w] { return w.laneScenario(0); };
    // with every lane in use the Sweep tab says so in its own status line: no box, no status bar
    ss.loadIntoLane = [&w](const Scenario& s) { return w.session().whyNoNewLane().isEmpty() && w.addLaneScenario(s); };
    ss.loadIntoLaneA = [&w](const Params& p) { w.loadLaneParams(0, p); };
    t.sweep = new SweepView(ss, w.centralTabs());
    t.sweep->setObjectName(QStringLiteral("sweepView"));
    const int si = w.centralTabs()->addTab(t.sweep, QObject::tr("Sweep"));
    w.centralTabs()->setTabToolTip(si, QObject::tr("One or two parameters over ranges on top of lane A: a KPI "
                                                   "as a line or a heat map"));
    OperabilityView::Source os;
    os.laneCount = [&w] { return w.laneCount(); };
    os.laneScenario = [&w](int lane) { return w.laneScenario(lane); };
    os.loadIntoLaneA = [&w](const Params& p) { w.loadLaneParams(0, p); };
    t.operability = new OperabilityView(os, w.centralTabs());
    t.operability->setObjectName(QStringLiteral("operabilityView"));
    const int oi = w.centralTabs()->addTab(t.operability, QObject::tr("Operability"));
    w.centralTabs()->setTabToolTip(oi, QObject::tr("Hs x Tp tables of pass/fail against a criterion, one per lane"));
    return t;
}

}  // namespace heavelab::ui
