// MainWindow's reactions to the worker: batches to the charts, KPIs to the dock, run state to
// the status line and tool bar, applied or refused edits and failures as messages, scenario
// loads and lane counts to every view.
#include <QStatusBar>

#include <cstdint>
#include <vector>

#include "ui/session/messages.h"
#include "ui/session/scenario_session.h"
#include "ui/session/sim_controller.h"
#include "ui/views/bode_panel.h"
#include "ui/views/event_log_panel.h"
#include "ui/views/kpi_panel.h"
#include "ui/views/main_window.h"
#include "ui/views/parameter_panel.h"
#include "ui/views/plot_panel.h"
#include "ui/views/spectrum_panel.h"
#include "ui/views/window/instructor_station.h"
#include "ui/views/window/lanes_menu.h"
#include "ui/views/window/run_tool_bar.h"
#include "ui/views/window/status_line.h"

namespace heavelab::ui {
namespace {

QString describeKeys(const QStringList& keys) {
    QStringList labels;
    for (const QString& k : keys) {
        const ParamSpec* s = findParam(k.toStdString());
        labels << (s != nullptr ? qstr(s->label).toLower() : k);
    }
    return labels.join(QStringLiteral(", "));
}

}  // namespace

void MainWindow::onBatch(const SimBatch& b) {
    // a new run: the previous run's KPIs are void (restart, preset or scenario load)
    const std::uint64_t shown = kpi_->result().runId;
    if (shown != 0 && b.runId > shown) kpi_->clear();
    plot_->onBatch(b);
    instructor_->eventLog()->refresh();
}

void MainWindow::onKpi(const KpiResult& r) {
    // results of an older run may still be queued after a restart: never show them
    if (r.runId < controller_->runStore(0).runId() || r.lane >= controller_->laneCount()) return;
    kpi_->setLaneResult(r);
}

void MainWindow::onStatus(const RunStatus& st) {
    if (st.lanes != kpi_->lanes()) showLanes(st.lanes);
    statusLine_->showStatus(st, controller_->runStore());
    toolBar_->showStatus(st);
}

void MainWindow::onParamsApplied(const ParamsReport& r) {
    if (r.lane == params_->lane()) params_->setParams(r.params);
    if (r.lane >= 0) bode_->setParams(r.lane, r.params);  // the frequency response follows every edit
    if (r.lane >= 0) spectrum_->setParams(r.lane, r.params);
    updateTitle();
    plot_->drawPromptly();  // the edit's effect is on screen within ~100 ms
    if (!r.message.isEmpty()) showInfo(r.message);
    if (r.keys.contains(QStringLiteral("*"))) return;  // scenario loads announce themselves
    if (r.effect == EditEffect::kRestarted) {
        showInfo(tr("Changed %1: the string was re-balanced and the run restarted from the new "
                    "equilibrium at t = 0 s")
                     .arg(describeKeys(r.keys)));
    } else if (r.effect == EditEffect::kContinued) {
        showInfo(tr("Applied %1 at t = %2 s").arg(describeKeys(r.keys)).arg(r.t, 0, 'f', 2));
    } else if (controller_->status().state == RunState::kFailed) {
        showInfo(tr("Changed %1; it takes effect at Reset").arg(describeKeys(r.keys)));
    }
}

void MainWindow::onParamsRejected(const ParamsReport& r) {
    if (r.lane == params_->lane()) params_->setParams(controller_->params(params_->lane()));  // controls back
    showError(tr("Parameter refused"), r.message);
}

void MainWindow::onRunFailed(const QString& message, double t) {
    toolBar_->showRunState(RunState::kFailed);
    showError(tr("Simulation stopped"),
              tr("The simulation stopped at t = %1 s: %2\n\nThe run is paused and the data up to "
                 "that time stays on screen. Change parameters if needed and press Reset.")
                  .arg(t, 0, 'f', 3)
                  .arg(message));
}

void MainWindow::onScenarioLoaded(int lane) {
    kpi_->setLanes(session_->laneTitles());  // the headings name each lane's scenario
    if (lane != 0) return;
    kpi_->clear();
    updateTitle();
}

void MainWindow::showLanes(int n) {
    std::vector<const RunStore*> stores;
    for (int l = 0; l < n; ++l) stores.push_back(&controller_->runStore(l));
    plot_->setStores(stores);
    for (int l = 0; l < n; ++l) spectrum_->setParams(l, controller_->params(l));
    spectrum_->setStores(stores);
    instructor_->eventLog()->setStores(stores);
    params_->setLaneCount(n);
    kpi_->setLanes(session_->laneTitles());
    bode_->setLaneCount(n);
    for (int l = 0; l < n; ++l) bode_->setParams(l, controller_->params(l));
    lanesMenu_->rebuild();
}

}  // namespace heavelab::ui
