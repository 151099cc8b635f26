// FileMenu: the window's File menu (object name "fileMenu") — open / open recent / save the
// scenario, chart and CSV exports, the report, Quit — with the file dialogs in front of the
// window's actions, the recent files and the folder the dialogs start in. The training
// station adds its session entries above Quit (sessionPlace()).
// Thread: UI thread only.
#pragma once

#include <QMenu>
#include <QStringList>

namespace heavelab::ui {

class MainWindow;

class FileMenu : public QMenu {
    Q_OBJECT
  public:
    static constexpr int kMaxRecentFiles = 8;
    static constexpr double kAskAboveCsvBytes = 1e9;  // a CSV export larger than this asks first

    explicit FileMenu(MainWindow& window);

    // Where the session entries go: before the separator above Quit.
    QAction* sessionPlace() const { return quitSeparator_; }

    QStringList recentFiles() const { return recent_; }
    void setRecentFiles(const QStringList& files);
    void addRecent(
        const QString& path);  // most recent first; remembered when the window uses settings
    QString lastDir() const { return lastDir_; }
    void setLastDir(const QString& dir) { lastDir_ = dir; }
    void rememberDirOf(const QString& path);
    QString dialogDir() const;  // lastDir, or the home folder
    // "<dir>/heavelab-<scenario>": what the export dialogs suggest.
    QString exportBaseName() const;

    void openScenarioDialog();
    // True once the scenario was saved; false if the dialog was cancelled or the save failed.
    bool saveScenarioDialog();
    // png, svg, pdf or csv: the format then follows the extension typed (exportCharts)
    void exportDialog(const QString& kind);
    void reportDialog();

  private:
    void updateRecentMenu();
    bool confirmCsvSize();  // true to go ahead; asks above kAskAboveCsvBytes, saying the size

    MainWindow& window_;
    QMenu* recentMenu_ = nullptr;
    QAction* quitSeparator_ = nullptr;
    QStringList recent_;
    QString lastDir_;
};

}  // namespace heavelab::ui
