// MainWindow's public actions: scenarios and lanes (through the ScenarioSession's one load()),
// the window's fit to the screen, exports, and the entry points of the instructor and training
// stations.
#include <QFile>
#include <QFileInfo>
#include <QMessageBox>
#include <QScreen>

#include <exception>
#include <filesystem>

#include "model/io/csv_writer.h"
#include "ui/session/messages.h"
#include "ui/session/run_store.h"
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
        // the model's one line already names the file and where in it the fault is
        showError(tr("Open scenario"), shortMessage(e.what()));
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
    QMessageBox box(QMessageBox::Question, tr("Unsaved changes"),
                    tr("The scenario has unsaved changes (%1). Save them before you %2?")
                        .arg(changed.join(QStringLiteral(", ")), what),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("unsavedChangesBox"));
    box.setDefaultButton(QMessageBox::Save);
    box.setEscapeButton(QMessageBox::Cancel);
    switch (box.exec()) {
        case QMessageBox::Save:
            return fileMenu_->saveScenarioDialog();  // a cancelled or failed save keeps the edits
        case QMessageBox::Discard:
            return true;
        default:
            return false;
    }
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

// ---- the window on the screen

// The default 1600 x 1000, or a geometry remembered from a larger screen, would put the docks off
// a 1280 x 800 laptop screen. Keep the window inside the screen's available area, less the window
// manager's frame.
void MainWindow::fitToScreen() {
    const QScreen* sc = screen();
    if (sc == nullptr) return;
    const QRect avail = sc->availableGeometry();
    constexpr int kFrameWidth = 8, kFrameHeight = 32;  // borders and title bar, typical
    const QSize room(avail.width() - kFrameWidth, avail.height() - kFrameHeight);
    if (isMaximized() || isFullScreen()) return;
    if (width() <= room.width() && height() <= room.height() && avail.contains(geometry().topLeft())) return;
    resize(size().boundedTo(room));
    move(avail.topLeft());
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

// A chart export writes the format its name's extension says: a mismatch is refused, nothing is
// written (an "SVG" named charts.png would be an SVG no viewer opens as PNG).
QString MainWindow::chartNameMismatch(const QString& path, const QString& format) const {
    if (chartFormatOf(path) == format) return {};
    return tr("%1: a %2 export needs a file name ending in .%3").arg(QFileInfo(path).fileName(), format.toUpper(), format);
}

bool MainWindow::exportChartsPng(const QString& path) {
    if (const QString err = chartNameMismatch(path, QStringLiteral("png")); !err.isEmpty())
        return finishExport(tr("charts"), path, err);
    plot_->refreshNow();
    return finishExport(tr("charts"), path, ui::exportChartsPng(*plot_, path));
}

bool MainWindow::exportChartsSvg(const QString& path) {
    if (const QString err = chartNameMismatch(path, QStringLiteral("svg")); !err.isEmpty())
        return finishExport(tr("charts"), path, err);
    plot_->refreshNow();
    return finishExport(tr("charts"), path,
                        ui::exportChartsSvg(*plot_, path, qstr(document().base().title)));
}

bool MainWindow::exportChartsPdf(const QString& path) {
    if (const QString err = chartNameMismatch(path, QStringLiteral("pdf")); !err.isEmpty())
        return finishExport(tr("charts"), path, err);
    plot_->refreshNow();
    return finishExport(tr("charts"), path,
                        ui::exportChartsPdf(*plot_, path, qstr(document().base().title)));
}

bool MainWindow::exportCharts(const QString& path) {
    const QString format = chartFormatOf(path);
    if (format == QLatin1String("png")) return exportChartsPng(path);
    if (format == QLatin1String("svg")) return exportChartsSvg(path);
    if (format == QLatin1String("pdf")) return exportChartsPdf(path);
    return finishExport(tr("charts"), path,
                        tr("%1: the file name must end in .png, .svg or .pdf").arg(QFileInfo(path).fileName()));
}

double MainWindow::csvSizeEstimate() const {
    // numbers in the shortest round-trip form: 16.5 to 18.6 bytes a field (comma included) in
    // the presets' CSVs; a lane column adds "B," to every row
    constexpr double kBytesPerField = 17.5;
    const int lanes = laneCount();
    const double row = static_cast<double>(csvColumns().size()) * kBytesPerField + (lanes > 1 ? 2.0 : 0.0);
    double rows = 0;
    for (int l = 0; l < lanes; ++l) rows += static_cast<double>(controller_->runStore(l).rows());
    return rows * row;
}

void MainWindow::exportCsv(const QString& path) {
    showInfo(tr("Exporting the run data to %1 \u2026").arg(path));
    statusLine_->showCsvProgress(-1);
    controller_->exportCsv(path);
}

bool MainWindow::exportReport(const QString& path) { return exportReport(path, ReportOptions{}); }

bool MainWindow::exportReport(const QString& path, const ReportOptions& options) {
    const QString err = report_->start(path, options);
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
