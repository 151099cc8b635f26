// MainWindow: the HeaveLab desktop window — a composer. It owns the SimController (the run),
// the ScenarioSession (where each lane's scenario came from) and the views, and routes their
// signals; what it shows is read from those, it keeps no copy.
//   centre: PlotPanel (four live charts), Frequency response, Sweep, Operability;
//   right docks: ParameterPanel, KpiPanel, Instructor, Event log;
//   toolbar: RunToolBar (window/run_tool_bar.h); status bar: StatusLine (window/status_line.h);
//   menus: File (window/file_menu.h), Presets, Run, Lanes (window/lanes_menu.h), View,
//   Exercises (window/instructor_station.h), Help; the driller's console and session replay
//   in window/training_station.h.
// Errors (bad files, refused edits, solver failures) never block: they go to lastError(), the
// status bar and a non-modal message box (findable with findChildren<QMessageBox*>()), and the
// last good data stays on screen. Long work (CSV export, the report's KPI runs) runs off the UI
// thread with progress and Cancel in the status bar.
// Thread: UI thread only. The simulation runs on the SimController's worker thread.
#pragma once

#include <QMainWindow>
#include <QStringList>

#include <memory>
#include <vector>

#include "model/io/scenario.h"
#include "model/training/faults.h"
#include "ui/session/scenario_document.h"
#include "ui/session/session_types.h"

class QTabWidget;

namespace heavelab::ui {

class BodePanel;
class SpectrumPanel;
class ConsolePanel;
class EventLogPanel;
class FileMenu;
class InstructorPanel;
class InstructorStation;
class KpiPanel;
class LanesMenu;
class ParameterPanel;
class PlotPanel;
class ReportExport;
struct ReportOptions;
class RunToolBar;
class ScenarioSession;
class SessionReplay;
class SimController;
class StatusLine;
class TrainingStation;

class MainWindow : public QMainWindow {
    Q_OBJECT
  public:
    struct Options {
        bool useSettings = true;  // restore/save layout and recent files (QSettings)
        bool interactive = true;  // show message boxes (headless runs print to stderr instead)
        QString recordBase;       // parent of the run-record directory; empty = cache location
    };

    MainWindow();
    explicit MainWindow(const Options& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    const Options& options() const { return options_; }
    SimController& controller() { return *controller_; }
    ScenarioSession& session() { return *session_; }
    PlotPanel* plotPanel() const { return plot_; }
    ParameterPanel* parameterPanel() const { return params_; }
    KpiPanel* kpiPanel() const { return kpi_; }
    BodePanel* bodePanel() const { return bode_; }
    SpectrumPanel* spectrumPanel() const { return spectrum_; }
    QTabWidget* centralTabs() const { return tabs_; }
    RunToolBar* runToolBar() const { return toolBar_; }
    StatusLine* statusLine() const { return statusLine_; }
    FileMenu* fileMenu() const { return fileMenu_; }

    // Scenario handling. Each returns false (and reports lastError()) on failure.
    bool loadPreset(const QString& id);
    // Interactive windows ask before unsaved edits of the scenario are discarded (Open, Presets,
    // exercises, Quit): Save (the save dialog), Discard or Cancel. `what` completes "before you
    // ...": "quit", "open x.json". True = go ahead.
    bool mayDiscardEdits(const QString& what);
    bool openScenario(const QString& path);
    bool saveScenario(const QString& path, const QString& title = QString());
    // Comparison lanes (B, C) on lane A's sea: a preset id or a scenario file each.
    bool addLane(const QString& presetOrFile);
    void duplicateLaneA();
    void removeLane(int lane);
    int laneCount() const;
    bool saveLaneScenario(int lane, const QString& path);
    // What lane `lane` runs (ScenarioSession::laneScenario).
    Scenario laneScenario(int lane) const;
    // A new lane running this scenario's parameters on lane A's sea (a sweep case, a study cell).
    bool addLaneScenario(const Scenario& s);
    // New parameters for one lane (lane A's sea becomes every lane's); every lane restarts.
    void loadLaneParams(int lane, const Params& p);
    const ScenarioDocument& document() const;

    // The instructor station (window/instructor_station.h). Each returns false (and reports
    // lastError()) if refused.
    InstructorPanel* instructorPanel() const;
    EventLogPanel* eventLog() const;
    bool loadExercise(const QString& id);
    bool triggerFault(FaultId fault, double size);
    bool addFaultToExercise(FaultId fault, double size, double t);
    bool setTimeline(const std::vector<ScenarioEvent>& events);
    void takeSnapshot(const QString& name);
    void backtrack(int snapshotId);
    void freeze(bool frozen);

    // Exports. The CSV export is asynchronous (the run is recomputed on a pool thread, with
    // progress and Cancel in the status bar): csvExportFinished().
    // The chart exports refuse a name whose extension says another format; exportCharts picks
    // the format from the extension (.png, .svg, .pdf) and refuses any other.
    bool exportCharts(const QString& path);
    bool exportChartsPng(const QString& path);
    bool exportChartsSvg(const QString& path);
    bool exportChartsPdf(const QString& path);
    void exportCsv(const QString& path);
    // The CSV export's size in bytes, estimated from the rows of every lane (the File menu asks
    // before one over 1 GB).
    double csvSizeEstimate() const;
    // The one-click PDF report (report/run_report.h), asynchronous: its KPI runs go to pool
    // threads (progress and Cancel in the status bar), then it is written atomically and
    // reportFinished() follows. False (and lastError()) if refused at once.
    bool exportReport(const QString& path);
    bool exportReport(const QString& path, const ReportOptions& options);
    void cancelReport();
    ReportExport& reportExport() { return *report_; }

    void setSpeed(double speed);  // 0.1, 1, 10 or kAsFastAsPossible
    double speed() const;
    void setStopTime(double t);  // kNoStopTime = never

    // The training station (window/training_station.h). saveSession is asynchronous:
    // sessionSaveFinished().
    ConsolePanel* consolePanel() const;
    QWidget* consoleWindow() const;
    void showConsole();
    void saveSession(const QString& path);
    bool openSession(const QString& path);  // enters replay mode
    void leaveReplay();                     // back to the live run
    SessionReplay* replay() const;
    bool writeDebrief(const QString& path);  // of the replayed session; false + lastError()
    TrainingStation* training() const { return training_; }

    QString lastError() const { return lastError_; }
    QStringList recentFiles() const;

    // Messages of the window and its parts: errors also to lastError() and a non-modal box.
    void showError(const QString& title, const QString& text);
    void showInfo(const QString& text);
    void updateTitle();
    // The views follow the controller's lanes (live stores on the charts, columns, selectors).
    void showLanes(int n);

  public slots:
    void start();
    void pause();
    void step();
    void reset();

  signals:
    void csvExportFinished(bool ok, const QString& message);
    void reportFinished(bool ok, const QString& message);
    void sessionSaveFinished(bool ok, const QString& message);
    void errorReported(const QString& message);

  protected:
    void closeEvent(QCloseEvent* e) override;

  private:
    void buildMenus();
    void buildDocks();
    void connectController();
    void connectJobs();
    void onScenarioLoaded(int lane);
    void onStatus(const RunStatus& st);
    void onBatch(const SimBatch& b);
    void onKpi(const KpiResult& r);
    void onParamsApplied(const ParamsReport& r);
    void onParamsRejected(const ParamsReport& r);
    void onRunFailed(const QString& message, double t);
    bool finishExport(const QString& what, const QString& path, const QString& err);
    QString chartNameMismatch(const QString& path, const QString& format) const;
    void fitToScreen();
    void restoreSettings();
    void saveSettings();

    Options options_;
    std::unique_ptr<SimController> controller_;
    std::unique_ptr<ScenarioSession> session_;
    PlotPanel* plot_ = nullptr;
    BodePanel* bode_ = nullptr;
    SpectrumPanel* spectrum_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    ParameterPanel* params_ = nullptr;
    KpiPanel* kpi_ = nullptr;
    RunToolBar* toolBar_ = nullptr;
    StatusLine* statusLine_ = nullptr;
    FileMenu* fileMenu_ = nullptr;
    LanesMenu* lanesMenu_ = nullptr;
    InstructorStation* instructor_ = nullptr;
    TrainingStation* training_ = nullptr;
    ReportExport* report_ = nullptr;
    QString lastError_;
};

}  // namespace heavelab::ui
