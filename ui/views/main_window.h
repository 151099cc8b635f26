// MainWindow: the HeaveLab desktop window — a composer: it owns the SimController (session) and
// the ScenarioDocument, lays out the views and routes their signals; the state lives in those.
//   centre: PlotPanel (four live charts); right docks: ParameterPanel, KpiPanel;
//   toolbar: start / pause / step / reset, speed, rolling window, stop time, follow live;
//   menus: File (open/save scenario, recent files, chart and CSV exports), Presets, Run, View.
// Errors (bad files, refused edits, solver failures) never block: they go to lastError(), the
// status bar and a non-modal message box (findable with findChildren<QMessageBox*>()), and the
// last good data stays on screen.
// Thread: UI thread only. The simulation runs on the SimController's worker thread.
#pragma once

#include <QMainWindow>
#include <QStringList>

#include <array>
#include <memory>

#include "model/training/faults.h"
#include "model/io/scenario.h"
#include "ui/session/scenario_document.h"
#include "ui/session/session_types.h"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QMenu;
class QProgressBar;
class QToolButton;
class QSlider;
class QSpinBox;
class QTabWidget;
class QToolBar;

namespace heavelab::ui {

class BodePanel;
class ConsolePanel;
class EventLogPanel;
class InstructorPanel;
class KpiPanel;
class SessionReplay;
class ParameterPanel;
class PlotPanel;
class SimController;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    struct Options {
        bool useSettings = true;   // restore/save layout and recent files (QSettings)
        bool interactive = true;   // show message boxes (headless runs print to stderr instead)
        QString recordBase;        // parent of the run-record directory; empty = cache location
    };
    static constexpr int kMaxRecentFiles = 8;

    MainWindow();
    explicit MainWindow(const Options& options, QWidget* parent = nullptr);
    ~MainWindow() override;

    SimController& controller() { return *controller_; }
    PlotPanel* plotPanel() const { return plot_; }
    ParameterPanel* parameterPanel() const { return params_; }
    KpiPanel* kpiPanel() const { return kpi_; }
    BodePanel* bodePanel() const { return bode_; }
    QTabWidget* centralTabs() const { return tabs_; }

    // Scenario handling. Each returns false (and reports lastError()) on failure.
    bool loadPreset(const QString& id);
    // Interactive windows ask before unsaved edits of the scenario are discarded.
    bool mayDiscardEdits(const QString& what);
    bool openScenario(const QString& path);
    bool saveScenario(const QString& path, const QString& title = QString());
    // Comparison lanes (B, C) on lane A's sea: a preset id or a scenario file each.
    bool addLane(const QString& presetOrFile);
    void duplicateLaneA();
    void removeLane(int lane);
    int laneCount() const { return lanes_; }
    bool saveLaneScenario(int lane, const QString& path);
    // What lane `lane` runs: lane A the document's scenario (its events included) with the
    // applied parameters; lanes B, C their source scenario on lane A's sea, without events.
    Scenario laneScenario(int lane) const;
    // A new lane running this scenario's parameters on lane A's sea (a sweep case, a study cell).
    bool addLaneScenario(const Scenario& s);
    // New parameters for one lane (lane A's sea becomes every lane's); every lane restarts.
    void loadLaneParams(int lane, const Params& p);
    const ScenarioDocument& document() const { return document_; }

    // The instructor station (issue 10; main_window_instructor.cpp). Each returns false (and
    // reports lastError()) if refused.
    InstructorPanel* instructorPanel() const { return instructor_; }
    EventLogPanel* eventLog() const { return eventLog_; }
    bool loadExercise(const QString& id);  // resources/exercises: menu Exercises
    bool triggerFault(FaultId fault, double size);
    bool addFaultToExercise(FaultId fault, double size, double t);
    // A new timeline for the document (marks it modified) and the run (future events follow).
    bool setTimeline(const std::vector<ScenarioEvent>& events);
    void takeSnapshot(const QString& name);
    void backtrack(int snapshotId);
    void freeze(bool frozen);  // pause / resume the simulation clock

    // Exports; the CSV export is asynchronous (the run is recomputed on a pool thread, with
    // progress and Cancel in the status bar): csvExportFinished().
    bool exportChartsPng(const QString& path);
    bool exportChartsSvg(const QString& path);
    bool exportChartsPdf(const QString& path);
    void exportCsv(const QString& path);
    // The one-click PDF report (ui/views/report/run_report.h), written atomically.
    bool exportReport(const QString& path);

    void setSpeed(double speed);   // 0.1, 1, 10 or kAsFastAsPossible
    double speed() const { return speed_; }
    void setStopTime(double t);    // kNoStopTime = never

    // ---- training (issue 10; main_window_training.cpp): the driller's console window, session
    // record/replay, debrief. saveSession is asynchronous: sessionSaveFinished().
    ConsolePanel* consolePanel() const { return console_; }
    QWidget* consoleWindow() const { return consoleWindow_; }
    void showConsole();
    void saveSession(const QString& path);
    bool openSession(const QString& path);   // enters replay mode
    void leaveReplay();                      // back to the live run
    SessionReplay* replay() const { return replay_.get(); }
    bool writeDebrief(const QString& path);  // of the replayed session; false + lastError()

    QString lastError() const { return lastError_; }
    QStringList recentFiles() const { return recent_; }

public slots:
    void start();
    void pause();
    void step();
    void reset();

signals:
    void csvExportFinished(bool ok, const QString& message);
    void sessionSaveFinished(bool ok, const QString& message);
    void errorReported(const QString& message);

protected:
    void closeEvent(QCloseEvent* e) override;

private:
    void buildActions();
    void buildMenus();
    void buildToolBar();
    void buildDocks();
    void buildStatusBar();
    void buildInstructor();       // docks "Instructor" and "Event log", menu "Exercises"
    void showTimeInCharts(double t);
    void connectController();
    void fitDefaultSizeToScreen();
    void restoreSettings();
    void saveSettings();
    void addRecent(const QString& path);
    void updateRecentMenu();
    void updateTitle();
    void updateRunActions();
    void onStatus(const RunStatus& st);
    void onBatch(const SimBatch& b);
    void setLanes(int n);
    void updateLanesMenu();
    QStringList laneTitles() const;
    void onParamsApplied(const ParamsReport& r);
    void onParamsRejected(const ParamsReport& r);
    void onRunFailed(const QString& message, double t);
    void showError(const QString& title, const QString& text);
    void showInfo(const QString& text);
    QString exportBaseName() const;
    bool finishExport(const QString& what, const QString& path, const QString& err);
    // file-dialog front ends for the menu actions
    void openScenarioDialog();
    void saveScenarioDialog();
    void exportDialog(const QString& kind);
    void buildTraining();
    void saveSessionDialog();
    void openSessionDialog();
    void debriefDialog();
    void updateReplayBar(double t);

    Options options_;
    std::unique_ptr<SimController> controller_;
    PlotPanel* plot_ = nullptr;
    ParameterPanel* params_ = nullptr;
    KpiPanel* kpi_ = nullptr;
    BodePanel* bode_ = nullptr;
    QTabWidget* tabs_ = nullptr;
    InstructorPanel* instructor_ = nullptr;
    EventLogPanel* eventLog_ = nullptr;
    ScenarioDocument document_;
    std::uint64_t runId_ = 0;   // newest run seen (batches, KPIs)
    int lanes_ = 1;
    std::array<Scenario, kMaxLanes> laneScenario_;  // where lanes B, C came from (titles)
    QMenu* lanesMenu_ = nullptr;
    bool trimWarned_ = false;
    double speed_ = 1.0;
    RunStatus status_;
    QString lastError_;
    QStringList recent_;
    QString lastDir_;

    QAction* actStart_ = nullptr;
    QAction* actPause_ = nullptr;
    QAction* actStep_ = nullptr;
    QAction* actReset_ = nullptr;
    QAction* actFollow_ = nullptr;
    QAction* actZoomIn_ = nullptr;
    QAction* actZoomOut_ = nullptr;
    QAction* actRunStart_ = nullptr;
    QList<QAction*> speedActions_;
    QMenu* recentMenu_ = nullptr;
    QComboBox* speedBox_ = nullptr;
    QSpinBox* windowBox_ = nullptr;
    QDoubleSpinBox* stopBox_ = nullptr;
    QLabel* timeLabel_ = nullptr;
    QLabel* rtfLabel_ = nullptr;
    QLabel* warningLabel_ = nullptr;
    QLabel* stateLabel_ = nullptr;
    QLabel* recordLabel_ = nullptr;
    QProgressBar* csvProgress_ = nullptr;
    QToolButton* csvCancel_ = nullptr;

    // training
    ConsolePanel* console_ = nullptr;
    QWidget* consoleWindow_ = nullptr;
    std::unique_ptr<SessionReplay> replay_;
    QString replayPath_;
    int replayCount_ = 0;
    QToolBar* replayBar_ = nullptr;
    QSlider* replaySlider_ = nullptr;
    QLabel* replayTime_ = nullptr;
    QComboBox* replaySpeed_ = nullptr;
    QAction* actReplayPlay_ = nullptr;
};

}  // namespace heavelab::ui
