#include "ui/views/window/file_menu.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>

#include "ui/session/messages.h"
#include "ui/views/chart_export.h"
#include "ui/session/run_store.h"
#include "ui/session/sim_controller.h"
#include "ui/views/main_window.h"
#include "ui/views/report/report_dialog.h"
#include "ui/views/report/report_export.h"

namespace heavelab::ui {

FileMenu::FileMenu(MainWindow& window) : QMenu(tr("&File"), window.menuBar()), window_(window) {
    setObjectName(QStringLiteral("fileMenu"));
    QAction* open = addAction(tr("&Open scenario\u2026"), this, &FileMenu::openScenarioDialog);
    open->setShortcut(QKeySequence::Open);
    recentMenu_ = addMenu(tr("Open &recent"));
    QAction* save = addAction(tr("&Save scenario as\u2026"), this, &FileMenu::saveScenarioDialog);
    save->setShortcut(QKeySequence::Save);
    addSeparator();
    addAction(tr("Export charts as &PNG\u2026"), this,
              [this] { exportDialog(QStringLiteral("png")); });
    addAction(tr("Export charts as S&VG\u2026"), this,
              [this] { exportDialog(QStringLiteral("svg")); });
    addAction(tr("Export charts as P&DF\u2026"), this,
              [this] { exportDialog(QStringLiteral("pdf")); });
    QAction* csv = addAction(tr("Export run data as &CSV\u2026"), this,
                             [this] { exportDialog(QStringLiteral("csv")); });
    csv->setStatusTip(tr("The whole run since t = 0, in the heavelab-cli CSV format"));
    QAction* report = addAction(tr("&Report\u2026"), this, &FileMenu::reportDialog);
    report->setStatusTip(
        tr("A PDF: changed keys, charts, KPIs (as heavelab-cli run), Bode, modes, parameters"));
    quitSeparator_ = addSeparator();
    QAction* quit = addAction(tr("&Quit"), &window_, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    updateRecentMenu();
}

void FileMenu::setRecentFiles(const QStringList& files) {
    recent_ = files;
    updateRecentMenu();
}

void FileMenu::addRecent(const QString& path) {
    const QString abs = QFileInfo(path).absoluteFilePath();
    recent_.removeAll(abs);
    recent_.prepend(abs);
    while (recent_.size() > kMaxRecentFiles) recent_.removeLast();
    updateRecentMenu();
    if (window_.options().useSettings) QSettings().setValue(QStringLiteral("recentFiles"), recent_);
}

void FileMenu::rememberDirOf(const QString& path) {
    lastDir_ = QFileInfo(path).absolutePath();
}

QString FileMenu::dialogDir() const {
    return lastDir_.isEmpty() ? QDir::homePath() : lastDir_;
}

QString FileMenu::exportBaseName() const {
    const ScenarioDocument& doc = window_.document();
    return dialogDir() + QStringLiteral("/heavelab-") +
           (doc.filePath().isEmpty() ? qstr(doc.base().id)
                                     : QFileInfo(doc.filePath()).completeBaseName());
}

void FileMenu::updateRecentMenu() {
    recentMenu_->clear();
    for (const QString& path : recent_) {
        QAction* a = recentMenu_->addAction(QFileInfo(path).fileName());
        a->setStatusTip(path);
        a->setToolTip(path);
        connect(a, &QAction::triggered, this, [this, path] {
            if (window_.mayDiscardEdits(tr("open %1").arg(QFileInfo(path).fileName())))
                window_.openScenario(path);
        });
    }
    recentMenu_->setEnabled(!recent_.isEmpty());
}

void FileMenu::openScenarioDialog() {
    const QString path = QFileDialog::getOpenFileName(&window_, tr("Open scenario"), dialogDir(),
                                                      tr("Scenario files (*.json);;All files (*)"));
    if (!path.isEmpty() && window_.mayDiscardEdits(tr("open %1").arg(QFileInfo(path).fileName())))
        window_.openScenario(path);
}

bool FileMenu::saveScenarioDialog() {
    const QString path = QFileDialog::getSaveFileName(&window_, tr("Save scenario"),
                                                      exportBaseName() + QStringLiteral(".json"),
                                                      tr("Scenario files (*.json)"));
    return !path.isEmpty() && window_.saveScenario(path);
}

void FileMenu::exportDialog(const QString& kind) {
    const QString filters[] = {tr("PNG image (*.png)"), tr("SVG drawing (*.svg)"),
                               tr("PDF document (*.pdf)"), tr("CSV table (*.csv)")};
    const int i = kind == QLatin1String("png")   ? 0
                  : kind == QLatin1String("svg") ? 1
                  : kind == QLatin1String("pdf") ? 2
                                                 : 3;
    const QString suggested =
        exportBaseName() + (i == 3 ? QStringLiteral("-run.") : QStringLiteral("-charts.")) + kind;
    QString path = QFileDialog::getSaveFileName(&window_, tr("Export"), suggested, filters[i]);
    if (path.isEmpty()) return;
    // the extension typed decides the format; a name without one gets the menu entry's
    if (QFileInfo(path).suffix().isEmpty()) path += QLatin1Char('.') + kind;
    if (!chartFormatOf(path).isEmpty() || i != 3) {
        window_.exportCharts(path);
    } else if (confirmCsvSize()) {
        window_.exportCsv(path);
    }
}

bool FileMenu::confirmCsvSize() {
    const double bytes = window_.csvSizeEstimate();
    if (!window_.options().interactive || bytes <= kAskAboveCsvBytes) return true;
    const auto answer = QMessageBox::question(
        &window_, tr("Large CSV export"),
        tr("The CSV of the whole run will be about %1 GB. Export it?").arg(bytes / 1e9, 0, 'f', 1),
        QMessageBox::Yes | QMessageBox::Cancel, QMessageBox::Cancel);
    return answer == QMessageBox::Yes;
}

void FileMenu::reportDialog() {
    const QString path = QFileDialog::getSaveFileName(
        &window_, tr("Report"), exportBaseName() + QStringLiteral("-report.pdf"),
        tr("PDF document (*.pdf)"));
    if (path.isEmpty()) return;
    const std::vector<Scenario> lanes = reportLanes(window_);
    const RunStore& store = window_.controller().runStore(0);
    ReportOptionsDialog options(&window_, store.empty() ? 0.0 : store.lastTime(),
                                reportChartRange(window_, lanes.front(), {}), window_.reportExport().lastOptions().notes);
    if (options.exec() == QDialog::Accepted) window_.exportReport(path, options.options());
}

}  // namespace heavelab::ui
