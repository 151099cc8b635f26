// MainWindow's public actions: scenarios and lanes (through the ScenarioSession's one load()),
// exports, and the entry points of the instructor and training stations.
#include <QFile>
#include <QMessageBox>

#include <exception>
#include <filesystem>

#include "ui/session/messages.h"
#include "ui/session/scenario_session.h"
#include "ui/session/sim_controller.h"
#include "ui/views/chart_export.h"
#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "ui/views/report/report_export.h"
#include "ui/views/window/file_menu.h"
#include "ui/views/window/instructor_station.h"
#include "ui/views/window/status_line.h"
#include "ui/views/window/training_station.h"

namespace heavelab::ui {

// ---- scenarios

bool MainWindow::loadPreset(const QString& id) {
    Scenario s;
    try {
        s = presetById(id.toStdString());
    } catch (const std::exception& e) {
        showError(tr("Unknown preset"), QString::fromUtf8(e.what()));
        return false;
    }
    session_->load(0, s);
    showInfo(tr("Preset %1 loaded: %2").arg(id, qstr(document().base().description)));
    return true;
}

bool MainWindow::openScenario(const QString& path) {
    Scenario s;
    try {
        // the model's reader: the same size cap, depth limit and messages as heavelab-cli
        s = loadScenarioFile(std::filesystem::path(QFile::encodeName(path).toStdString()));
    } catch (const std::exception& e) {
        showError(tr("Open scenario"),
                  tr("%1 is not a valid scenario file:\n%2").arg(path, shortMessage(e.what())));
        return false;
    }
    session_->load(0, s, path);
    fileMenu_->rememberDirOf(path);
    fileMenu_->addRecent(path);
    showInfo(tr("Opened %1").arg(path));
    return true;
}

bool MainWindow::saveScenario(const QString& path, const QString& title) {
    const QString err = session_->document().save(path, title);
    if (!err.isEmpty()) {
        showError(tr("Save scenario"), err);
        return false;
    }
    fileMenu_->rememberDirOf(path);
    fileMenu_->addRecent(path);
    updateTitle();
    showInfo(tr("Scenario saved to %1").arg(path));
    return true;
}

bool MainWindow::mayDiscardEdits(const QString& what) {
    const ScenarioDocument& doc = document();
    if (!options_.interactive || !doc.isModified()) return true;
    const QStringList changed =
        doc.changedKeys() + (doc.eventsModified() ? QStringList{tr("timeline")} : QStringList{});
    const auto answer =
        QMessageBox::question(this, tr("Unsaved changes"),
                              tr("The scenario has unsaved changes (%1). Discard them and %2?")
                                  .arg(changed.join(QStringLiteral(", ")), what),
                              QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
    return answer == QMessageBox::Discard;
}

const ScenarioDocument& MainWindow::document() const {
    return session_->document();
}

// ---- lanes

int MainWindow::laneCount() const {
    return controller_->laneCount();
}
Scenario MainWindow::laneScenario(int lane) const {
    return session_->laneScenario(lane);
}

bool MainWindow::addLane(const QString& presetOrFile) {
    const QString full = session_->whyNoNewLane();
    if (!full.isEmpty()) {
        showError(tr("Lanes"), full);
        return false;
    }
    Scenario s;
    try {
        s = ScenarioSession::resolve(presetOrFile);
    } catch (const std::exception& e) {
        showError(tr("Lanes"), tr("%1: neither a preset nor a readable scenario: %2")
                                   .arg(presetOrFile, shortMessage(e.what())));
        return false;
    }
    return addLaneScenario(s);
}

bool MainWindow::addLaneScenario(const Scenario& s) {
    const int lane = session_->nextLane();
    const QString err = session_->load(lane, s);
    if (!err.isEmpty()) {
        showError(tr("Lanes"), err);
        return false;
    }
    showInfo(tr("Lane %1: %2 on lane A's sea; every lane restarts at t = 0")
                 .arg(laneName(lane), qstr(s.title)));
    return true;
}

void MainWindow::duplicateLaneA() {
    if (!session_->whyNoNewLane().isEmpty()) return;
    Scenario s = document().base();
    s.params = controller_->params(0);
    s.id += " copy";
    const int lane = session_->nextLane();
    session_->load(lane, s);
    showInfo(tr("Lane %1: a copy of lane A; edit it with the lane selector of the Parameters dock")
                 .arg(laneName(lane)));
}

void MainWindow::removeLane(int lane) {
    session_->removeLane(lane);
}

bool MainWindow::saveLaneScenario(int lane, const QString& path) {
    if (lane == 0) return saveScenario(path);
    if (lane >= laneCount()) return false;
    const QString err = session_->saveLane(lane, path);
    if (!err.isEmpty()) {
        showError(tr("Save lane %1").arg(laneName(lane)), err);
        return false;
    }
    showInfo(tr("Lane %1 saved to %2").arg(laneName(lane), path));
    return true;
}

void MainWindow::loadLaneParams(int lane, const Params& p) {
    if (lane < 0 || lane >= laneCount()) return;
    controller_->loadParams(lane, p);
}

// ---- exports

bool MainWindow::finishExport(const QString& what, const QString& path, const QString& err) {
    if (!err.isEmpty()) {
        showError(tr("Export failed"), tr("Could not export the %1: %2").arg(what, err));
        return false;
    }
    fileMenu_->rememberDirOf(path);
    showInfo(tr("%1 saved to %2").arg(what, path));
    return true;
}

bool MainWindow::exportChartsPng(const QString& path) {
    plot_->refreshNow();
    return finishExport(tr("charts"), path, ui::exportChartsPng(*plot_, path));
}

bool MainWindow::exportChartsSvg(const QString& path) {
    plot_->refreshNow();
    return finishExport(tr("charts"), path,
                        ui::exportChartsSvg(*plot_, path, qstr(document().base().title)));
}

bool MainWindow::exportChartsPdf(const QString& path) {
    plot_->refreshNow();
    return finishExport(tr("charts"), path,
                        ui::exportChartsPdf(*plot_, path, qstr(document().base().title)));
}

void MainWindow::exportCsv(const QString& path) {
    showInfo(tr("Exporting the run data to %1 \u2026").arg(path));
    statusLine_->showCsvProgress(-1);
    controller_->exportCsv(path);
}

bool MainWindow::exportReport(const QString& path) {
    const QString err = report_->start(path);
    if (!err.isEmpty()) return finishExport(tr("report"), path, err);
    statusLine_->showReportProgress(0);
    showInfo(tr("Writing the report (re-running each lane to t_end for its KPIs)\u2026"));
    return true;
}

void MainWindow::cancelReport() {
    report_->cancel();
}

QStringList MainWindow::recentFiles() const {
    return fileMenu_->recentFiles();
}

// ---- the instructor station

InstructorPanel* MainWindow::instructorPanel() const {
    return instructor_->panel();
}
EventLogPanel* MainWindow::eventLog() const {
    return instructor_->eventLog();
}
bool MainWindow::loadExercise(const QString& id) {
    if (!instructor_->loadExercise(id)) return false;
    training_->askSessionPeople(document().base());
    return true;
}
bool MainWindow::triggerFault(FaultId fault, double size) {
    return instructor_->triggerFault(fault, size);
}
bool MainWindow::addFaultToExercise(FaultId fault, double size, double t) {
    return instructor_->addFaultToExercise(fault, size, t);
}
bool MainWindow::setTimeline(const std::vector<ScenarioEvent>& events) {
    return instructor_->setTimeline(events);
}
void MainWindow::takeSnapshot(const QString& name) {
    instructor_->takeSnapshot(name);
}
void MainWindow::backtrack(int snapshotId) {
    instructor_->backtrack(snapshotId);
}
void MainWindow::freeze(bool frozen) {
    instructor_->freeze(frozen);
}

// ---- the training station

ConsolePanel* MainWindow::consolePanel() const {
    return training_->consolePanel();
}
QWidget* MainWindow::consoleWindow() const {
    return training_->consoleWindow();
}
SessionReplay* MainWindow::replay() const {
    return training_->replay();
}
void MainWindow::showConsole() {
    training_->showConsole();
}
void MainWindow::saveSession(const QString& path) {
    training_->saveSession(path);
}
bool MainWindow::openSession(const QString& path) {
    return training_->openSession(path);
}
void MainWindow::leaveReplay() {
    training_->leaveReplay();
}
bool MainWindow::writeDebrief(const QString& path) {
    return training_->writeDebrief(path);
}

}  // namespace heavelab::ui
