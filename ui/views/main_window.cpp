#include "ui/views/main_window.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStatusBar>
#include <QStyle>
#include <QTabWidget>
#include <QToolBar>
#include <QToolButton>

#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>

#include "model/analysis/plausibility.h"
#include "ui/views/bode_panel.h"
#include "ui/views/chart_export.h"
#include "ui/views/display_units.h"
#include "ui/views/event_log_panel.h"
#include "ui/views/instructor_panel.h"
#include "ui/views/kpi_panel.h"
#include "ui/views/parameter_panel.h"
#include "ui/views/plot_panel.h"
#include "ui/views/report/run_report.h"
#include "ui/views/study/study_tabs.h"
#include "ui/session/sim_controller.h"
#include "ui/session/session_replay.h"
#include "ui/session/sim_worker.h"
#include "ui/views/wheel_guard.h"

namespace heavelab::ui {
namespace {

struct SpeedChoice {
    double factor;
    const char* label;
};
const SpeedChoice kSpeeds[] = {
    {0.1, QT_TRANSLATE_NOOP("MainWindow", "0.1\u00d7")},
    {1.0, QT_TRANSLATE_NOOP("MainWindow", "1\u00d7 real time")},
    {10.0, QT_TRANSLATE_NOOP("MainWindow", "10\u00d7")},
    {kAsFastAsPossible, QT_TRANSLATE_NOOP("MainWindow", "Max")},
};

QString paramLabel(const QString& key) {
    const ParamSpec* s = findParam(key.toStdString());
    return s != nullptr ? qstr(s->label).toLower() : key;
}

QString describeKeys(const QStringList& keys) {
    QStringList labels;
    for (const QString& k : keys) labels << paramLabel(k);
    return labels.join(QStringLiteral(", "));
}

}  // namespace

MainWindow::MainWindow() : MainWindow(Options{}) {}

MainWindow::MainWindow(const Options& options, QWidget* parent)
    : QMainWindow(parent), options_(options) {
    setObjectName(QStringLiteral("HeaveLabMainWindow"));
    try {
        document_.setPreset(presetById("A1"));
    } catch (const std::exception&) {
        // the defaults document stays
    }
    controller_ = std::make_unique<SimController>(document_.params(), nullptr, options_.recordBase);

    plot_ = new PlotPanel(this);
    plot_->setStore(&controller_->runStore());
    bode_ = new BodePanel(this);
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("centralTabs"));
    tabs_->setDocumentMode(true);
    tabs_->addTab(plot_, tr("Time series"));
    tabs_->addTab(bode_, tr("Frequency response"));
    tabs_->setTabToolTip(1, tr("Small-signal response from heave or seal force to bit load, rope load "
                               "and stroke; follows every edit"));
    setCentralWidget(tabs_);
    addStudyTabs(*this);  // Sweep, Operability (ui/views/study)
    buildActions();
    buildMenus();
    buildToolBar();
    buildDocks();
    buildStatusBar();
    buildInstructor();
    connectController();
    buildTraining();
    resize(1600, 1000);
    if (options_.useSettings) restoreSettings();
    updateTitle();
    updateRunActions();
}

MainWindow::~MainWindow() {
    // join the worker before the widgets it reports to go away
    controller_->shutdown();
}

// ---- construction

void MainWindow::buildActions() {
    QStyle* st = style();
    actStart_ = new QAction(st->standardIcon(QStyle::SP_MediaPlay), tr("&Start"), this);
    actStart_->setShortcut(Qt::Key_F5);
    actStart_->setStatusTip(tr("Run the simulation at the selected speed (F5)"));
    connect(actStart_, &QAction::triggered, this, &MainWindow::start);

    actPause_ = new QAction(st->standardIcon(QStyle::SP_MediaPause), tr("&Pause"), this);
    actPause_->setShortcut(Qt::Key_F6);
    actPause_->setStatusTip(tr("Pause the simulation (F6)"));
    connect(actPause_, &QAction::triggered, this, &MainWindow::pause);

    actStep_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipForward), tr("S&tep"), this);
    actStep_->setShortcut(Qt::Key_F7);
    actStep_->setStatusTip(tr("Advance %1 s of simulated time, then pause (F7)").arg(0.1));
    connect(actStep_, &QAction::triggered, this, &MainWindow::step);

    actReset_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipBackward), tr("&Reset"), this);
    actReset_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    actReset_->setStatusTip(tr("Back to t = 0 at the balanced equilibrium (Ctrl+R)"));
    connect(actReset_, &QAction::triggered, this, &MainWindow::reset);

    actFollow_ = new QAction(tr("&Follow live"), this);
    actFollow_->setIconText(tr("Follow"));
    actFollow_->setCheckable(true);
    actFollow_->setChecked(true);
    actFollow_->setShortcut(Qt::Key_End);
    actFollow_->setStatusTip(tr("Show the latest window of the run (End); wheel/drag on a chart "
                                "to zoom or pan into the past"));
    connect(actFollow_, &QAction::toggled, plot_, &PlotPanel::setFollowLive);
    connect(plot_, &PlotPanel::followLiveChanged, actFollow_, &QAction::setChecked);

    actZoomIn_ = new QAction(tr("Zoom &in"), this);
    actZoomIn_->setIconText(tr("In"));
    actZoomIn_->setToolTip(tr("Zoom in on time (Ctrl++; or the wheel over a chart)"));
    actZoomIn_->setShortcut(QKeySequence::ZoomIn);
    connect(actZoomIn_, &QAction::triggered, this, [this] {
        plot_->zoom(0.5, 0.5 * (plot_->viewStart() + plot_->viewEnd()));
    });
    actRunStart_ = new QAction(tr("Go to the &start of the run"), this);
    actRunStart_->setShortcut(Qt::Key_Home);
    actRunStart_->setStatusTip(tr("Show the first window of the run (Home); End follows live again"));
    connect(actRunStart_, &QAction::triggered, this, [this] { plot_->showRunStart(); });
    actZoomOut_ = new QAction(tr("Zoom &out"), this);
    actZoomOut_->setIconText(tr("Out"));
    actZoomOut_->setToolTip(tr("Zoom out in time (Ctrl+-)"));
    actZoomOut_->setShortcut(QKeySequence::ZoomOut);
    connect(actZoomOut_, &QAction::triggered, this, [this] {
        plot_->zoom(2.0, 0.5 * (plot_->viewStart() + plot_->viewEnd()));
    });

    auto* group = new QActionGroup(this);
    for (const SpeedChoice& s : kSpeeds) {
        auto* a = new QAction(tr(s.label), group);
        a->setCheckable(true);
        a->setChecked(s.factor == speed_);
        const double f = s.factor;
        connect(a, &QAction::triggered, this, [this, f] { setSpeed(f); });
        speedActions_ << a;
    }
}

void MainWindow::buildMenus() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open scenario\u2026"), this, &MainWindow::openScenarioDialog);
    open->setShortcut(QKeySequence::Open);
    recentMenu_ = file->addMenu(tr("Open &recent"));
    QAction* save = file->addAction(tr("&Save scenario as\u2026"), this, &MainWindow::saveScenarioDialog);
    save->setShortcut(QKeySequence::Save);
    file->addSeparator();
    file->addAction(tr("Export charts as &PNG\u2026"), this, [this] { exportDialog(QStringLiteral("png")); });
    file->addAction(tr("Export charts as S&VG\u2026"), this, [this] { exportDialog(QStringLiteral("svg")); });
    file->addAction(tr("Export charts as P&DF\u2026"), this, [this] { exportDialog(QStringLiteral("pdf")); });
    QAction* csv = file->addAction(tr("Export run data as &CSV\u2026"), this,
                                   [this] { exportDialog(QStringLiteral("csv")); });
    csv->setStatusTip(tr("The whole run since t = 0, in the heavelab-cli CSV format"));
    QAction* report = file->addAction(tr("&Report\u2026"), this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Report"), exportBaseName() + QStringLiteral("-report.pdf"),
                                                          tr("PDF document (*.pdf)"));
        if (!path.isEmpty()) exportReport(path);
    });
    report->setStatusTip(tr("A PDF: changed keys, charts, KPIs (as heavelab-cli run), Bode, modes, parameters"));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* presetsMenu = menuBar()->addMenu(tr("&Presets"));
    presetsMenu->setToolTipsVisible(true);
    for (const Scenario& s : presets()) {
        QAction* a = presetsMenu->addAction(QString::fromStdString(s.title));
        a->setToolTip(QString::fromStdString(s.description));
        a->setStatusTip(QString::fromStdString(s.description));
        const QString id = QString::fromStdString(s.id);
        connect(a, &QAction::triggered, this, [this, id] {
            if (mayDiscardEdits(tr("load preset %1").arg(id))) loadPreset(id);
        });
    }

    QMenu* run = menuBar()->addMenu(tr("&Run"));
    run->addAction(actStart_);
    run->addAction(actPause_);
    run->addAction(actStep_);
    run->addAction(actReset_);
    run->addSeparator();
    QMenu* speed = run->addMenu(tr("Speed"));
    speed->addActions(speedActions_);

    lanesMenu_ = menuBar()->addMenu(tr("&Lanes"));
    lanesMenu_->setToolTipsVisible(true);
    connect(lanesMenu_, &QMenu::aboutToShow, this, &MainWindow::updateLanesMenu);
    updateLanesMenu();

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->addAction(actFollow_);
    view->addAction(actRunStart_);
    view->addAction(actZoomIn_);
    view->addAction(actZoomOut_);
    view->addAction(tr("Reset chart &layout"), this, [this] { plot_->resetLayout(); });
    view->addSeparator();
    view->setObjectName(QStringLiteral("viewMenu"));

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("helpMenu"));
    help->addAction(tr("&About HeaveLab"), this, [this] {
        QMessageBox::about(this, tr("About HeaveLab"),
                           tr("<b>HeaveLab</b> %1<br>Drill string with active heave compensation "
                              "and impedance sub (Hatleskog &amp; Dunnigan model).<br>Qt %2, "
                              "SUNDIALS CVODE.")
                               .arg(QApplication::applicationVersion(), QString::fromLatin1(qVersion())));
    });
    updateRecentMenu();
}

void MainWindow::buildToolBar() {
    QToolBar* tb = addToolBar(tr("Run"));
    tb->setObjectName(QStringLiteral("runToolBar"));
    // compact: everything fits at 1024 px (icons with tooltips for the rarer actions)
    tb->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    tb->setIconSize(QSize(16, 16));
    tb->addAction(actStart_);
    tb->addAction(actPause_);
    tb->addAction(actStep_);
    tb->addAction(actReset_);
    tb->addSeparator();

    for (QAction* a : {actStep_, actReset_})
        if (auto* b = qobject_cast<QToolButton*>(tb->widgetForAction(a))) b->setToolButtonStyle(Qt::ToolButtonIconOnly);
    tb->addWidget(new QLabel(tr(" Speed "), tb));
    speedBox_ = new QComboBox(tb);
    for (const SpeedChoice& s : kSpeeds) speedBox_->addItem(tr(s.label));
    speedBox_->setCurrentIndex(1);
    speedBox_->setToolTip(tr("Simulated seconds per wall-clock second"));
    connect(speedBox_, &QComboBox::activated, this,
            [this](int i) { setSpeed(kSpeeds[i].factor); });
    tb->addWidget(speedBox_);

    tb->addWidget(new QLabel(tr(" Window "), tb));
    windowBox_ = new QSpinBox(tb);
    windowBox_->setRange(10, 600);
    windowBox_->setValue(60);
    windowBox_->setSuffix(tr(" s"));
    windowBox_->setSingleStep(10);
    windowBox_->setToolTip(tr("Length of the rolling time window shown while following live"));
    connect(windowBox_, &QSpinBox::valueChanged, this,
            [this](int s) { plot_->setWindowSeconds(static_cast<double>(s)); });
    tb->addWidget(windowBox_);

    tb->addWidget(new QLabel(tr(" Stop at "), tb));
    stopBox_ = new QDoubleSpinBox(tb);
    stopBox_->setRange(0, SimWorker::kOpenEndTime);
    stopBox_->setDecimals(1);
    stopBox_->setSuffix(tr(" s"));
    stopBox_->setSpecialValueText(tr("never"));
    stopBox_->setKeyboardTracking(false);
    stopBox_->setToolTip(tr("Pause automatically when the simulated time reaches this value "
                            "(e.g. the scenario's t_end)"));
    connect(stopBox_, &QDoubleSpinBox::valueChanged, this,
            [this](double t) { controller_->setStopTime(t > 0 ? t : kNoStopTime); });
    tb->addWidget(stopBox_);
    WheelGuard::protect(tb, nullptr);  // the wheel passing over the toolbar changes nothing
    tb->addSeparator();
    tb->addAction(actFollow_);
    tb->addAction(actZoomIn_);
    tb->addAction(actZoomOut_);
}

void MainWindow::buildDocks() {
    params_ = new ParameterPanel([this](int lane) { return controller_->params(lane); });
    auto* scroll = new QScrollArea;
    scroll->setObjectName(QStringLiteral("parametersScroll"));
    scroll->setWidget(params_);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(params_->minimumSizeHint().width() + 24);
    // the wheel scrolls the panel; a control takes it only once it has focus
    WheelGuard::protect(params_, scroll);
    auto* pd = new QDockWidget(tr("Parameters"), this);
    pd->setObjectName(QStringLiteral("parametersDock"));
    pd->setWidget(scroll);
    pd->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable |
                    QDockWidget::DockWidgetClosable);
    addDockWidget(Qt::RightDockWidgetArea, pd);

    kpi_ = new KpiPanel;
    auto* kd = new QDockWidget(tr("KPIs"), this);
    kd->setObjectName(QStringLiteral("kpiDock"));
    kd->setWidget(kpi_);
    addDockWidget(Qt::RightDockWidgetArea, kd);
    resizeDocks({pd, kd}, {640, 300}, Qt::Vertical);
    resizeDocks({pd}, {330}, Qt::Horizontal);

    if (auto* view = menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"))) {
        view->addAction(pd->toggleViewAction());
        view->addAction(kd->toggleViewAction());
    }
    connect(params_, &ParameterPanel::editRequested, this, [this](int lane, P id, double v) {
        controller_->postEdit(lane, id, v);
    });
    connect(params_, &ParameterPanel::message, this, &MainWindow::showInfo);
    connect(kpi_, &KpiPanel::periodsChanged, this,
            [this](int n) { controller_->setKpiPeriods(static_cast<double>(n)); });
    connect(kpi_, &KpiPanel::modeChanged, this, [this](KpiMode m) { controller_->setKpiMode(m); });
    WheelGuard::protect(kpi_, nullptr);
}

void MainWindow::buildStatusBar() {
    warningLabel_ = new QLabel(this);
    warningLabel_->setStyleSheet(QStringLiteral("color: #b03a2e;"));
    warningLabel_->setToolTip(tr("Plausibility checks of the model (spec 13.3), over the last 0.1 s"));
    statusBar()->addPermanentWidget(warningLabel_);
    warningLabel_->hide();
    stateLabel_ = new QLabel(this);
    timeLabel_ = new QLabel(this);
    rtfLabel_ = new QLabel(this);
    for (QLabel* l : {stateLabel_, timeLabel_, rtfLabel_}) {
        l->setMinimumWidth(64);
        statusBar()->addPermanentWidget(l);
    }
    timeLabel_->setMinimumWidth(96);
    recordLabel_ = new QLabel(this);
    recordLabel_->setToolTip(tr("Size of the run record (all signals, float32) in the cache directory"));
    statusBar()->insertPermanentWidget(0, recordLabel_);
    csvProgress_ = new QProgressBar(this);
    csvProgress_->setMaximumWidth(160);
    csvProgress_->setFormat(tr("CSV %p%"));
    csvCancel_ = new QToolButton(this);
    csvCancel_->setText(tr("Cancel"));
    csvCancel_->setToolTip(tr("Cancel the CSV export (nothing is written)"));
    connect(csvCancel_, &QToolButton::clicked, this, [this] { controller_->cancelCsvExport(); });
    statusBar()->insertPermanentWidget(0, csvCancel_);
    statusBar()->insertPermanentWidget(0, csvProgress_);
    csvProgress_->hide();
    csvCancel_->hide();
    timeLabel_->setToolTip(tr("Simulated time"));
    rtfLabel_->setToolTip(tr("Real-time factor: simulated seconds per wall-clock second"));
}

void MainWindow::connectController() {
    SimController* c = controller_.get();
    connect(c, &SimController::batchReady, this, &MainWindow::onBatch);
    connect(c, &SimController::statusChanged, this, &MainWindow::onStatus);
    connect(c, &SimController::kpiReady, this, [this](const KpiResult& r) {
        // results of an older run may still be queued after a restart: never show them
        if (r.runId < runId_ || r.lane >= lanes_) return;
        runId_ = r.runId;
        kpi_->setLaneResult(r);
    });
    connect(c, &SimController::csvProgress, this, [this](long done, long total) {
        csvProgress_->setRange(0, 1000);
        csvProgress_->setValue(total > 0 ? static_cast<int>(1000.0 * static_cast<double>(done) / static_cast<double>(total)) : 0);
    });
    connect(c, &SimController::paramsApplied, this, &MainWindow::onParamsApplied);
    connect(c, &SimController::paramsRejected, this, &MainWindow::onParamsRejected);
    connect(c, &SimController::runFailed, this, &MainWindow::onRunFailed);
    connect(c, &SimController::stopTimeReached, this, [this](double t) {
        showInfo(tr("Paused at the stop time t = %1 s").arg(t, 0, 'f', 3));
    });
    connect(c, &SimController::csvExported, this,
            [this](const QString& path, bool ok, const QString& message) {
                csvProgress_->hide();
                csvCancel_->hide();
                if (!ok && message == QLatin1String("cancelled")) {
                    showInfo(tr("CSV export cancelled; nothing was written"));
                } else if (ok) {
                    showInfo(message.isEmpty() ? tr("Run data saved to %1").arg(path)
                                               : tr("Run data saved to %1 (%2)").arg(path, message));
                } else {
                    showError(tr("CSV export failed"), tr("Could not export the run data: %1").arg(message));
                }
                emit csvExportFinished(ok, message);
            });
    controller_->setKpiPeriods(kpi_->periods());
    controller_->setKpiMode(kpi_->mode());
}

// ---- run control

void MainWindow::start() { controller_->start(); }
void MainWindow::pause() { controller_->pause(); }
void MainWindow::step() { controller_->step(); }
void MainWindow::reset() {
    controller_->reset();
    showInfo(controller_->isRunning() ? tr("Restarted at t = 0 from the balanced equilibrium")
                            : tr("Reset to t = 0 at the balanced equilibrium"));
}

void MainWindow::onBatch(const SimBatch& b) {
    if (b.runId > runId_) {
        // a new run: the previous run's KPIs are void (restart, preset or scenario load)
        runId_ = b.runId;
        kpi_->clear();
    }
    plot_->onBatch(b);
    eventLog_->refresh();
}

void MainWindow::setSpeed(double speed) {
    speed_ = speed;
    controller_->setSpeed(speed);
    for (int i = 0; i < static_cast<int>(std::size(kSpeeds)); ++i) {
        const bool match = kSpeeds[i].factor == speed;
        speedActions_[i]->setChecked(match);
        if (match) {
            const QSignalBlocker b(speedBox_);
            speedBox_->setCurrentIndex(i);
        }
    }
}

void MainWindow::setStopTime(double t) {
    const QSignalBlocker b(stopBox_);
    stopBox_->setValue(std::isinf(t) ? 0.0 : t);
    controller_->setStopTime(t);
}

void MainWindow::onStatus(const RunStatus& st) {
    status_ = st;
    if (st.lanes != lanes_) setLanes(st.lanes);
    timeLabel_->setText(tr("t = %1 s").arg(st.simTime, 0, 'f', 2));
    timeLabel_->setToolTip(tr("Simulated time. CVODE: %1 steps, %2 RHS evaluations, %3 Jacobians; "
                              "%4 bit lift-offs, %5 touch-downs")
                               .arg(st.stats.steps)
                               .arg(st.stats.rhsEvals)
                               .arg(st.stats.jacEvals)
                               .arg(st.stats.liftOffs)
                               .arg(st.stats.touchDowns));
    // a warning shown while it persists (a running run reports every 0.1 s; keep it while paused)
    if (st.state == RunState::kRunning || st.warnings != 0) {
        QStringList w;
        for (const std::string& d : describePlausibility(st.warnings)) w << QString::fromStdString(d);
        warningLabel_->setText(w.join(QStringLiteral("; ")));
        warningLabel_->setVisible(!w.isEmpty());
    }
    recordLabel_->setText(st.recordTrimmed
                              ? tr("record %1 MB, charts from t = %2 s")
                                    .arg(static_cast<double>(st.recordBytes) / 1e6, 0, 'f', 0)
                                    .arg(controller_->runStore().firstTime(), 0, 'f', 0)
                              : tr("record %1 MB").arg(static_cast<double>(st.recordBytes) / 1e6, 0, 'f', 1));
    if (st.recordTrimmed && !trimWarned_) {
        trimWarned_ = true;
        showInfo(tr("The run record reached its size cap: the charts now start at a later time; "
                    "the CSV export still covers the whole run"));
    }
    if (!st.recordTrimmed) trimWarned_ = false;
    if (!st.recordError.isEmpty()) warningLabel_->setText(shortMessage(st.recordError));
    if (st.state == RunState::kRunning && st.realTimeFactor > 0)  // the last measured figure
        rtfLabel_->setText(tr("RTF %1\u00d7").arg(st.realTimeFactor, 0, 'f',
                                                   st.realTimeFactor < 10 ? 2 : 0));
    else
        rtfLabel_->setText(tr("RTF \u2013"));
    switch (st.state) {
        case RunState::kRunning: stateLabel_->setText(tr("Running")); break;
        case RunState::kPaused: stateLabel_->setText(tr("Paused")); break;
        case RunState::kFailed: stateLabel_->setText(tr("<b>Solver failed</b>")); break;
    }
    if (!stopBox_->hasFocus()) {
        const QSignalBlocker b(stopBox_);
        stopBox_->setValue(std::isinf(st.stopTime) ? 0.0 : st.stopTime);
    }
    updateRunActions();
}

void MainWindow::updateRunActions() {
    const bool running = status_.state == RunState::kRunning;
    const bool failed = status_.state == RunState::kFailed;
    actStart_->setEnabled(!running && !failed);
    actPause_->setEnabled(running);
    actStep_->setEnabled(!failed);
}

void MainWindow::onParamsApplied(const ParamsReport& r) {
    if (r.lane == 0) document_.setParams(r.base);  // without the exercise's events
    if (r.lane == params_->lane()) params_->setParams(r.params);
    if (r.lane >= 0) bode_->setParams(r.lane, r.params);  // the frequency response follows every edit
    updateTitle();
    plot_->drawPromptly();  // the edit's effect is on screen within ~100 ms
    if (!r.message.isEmpty()) showInfo(r.message);
    const bool whole = r.keys.contains(QStringLiteral("*"));
    if (whole) return;  // scenario loads announce themselves
    if (r.effect == EditEffect::kRestarted) {
        showInfo(tr("Changed %1: the string was re-balanced and the run restarted from the new "
                    "equilibrium at t = 0 s")
                     .arg(describeKeys(r.keys)));
    } else if (r.effect == EditEffect::kContinued) {
        showInfo(tr("Applied %1 at t = %2 s").arg(describeKeys(r.keys)).arg(r.t, 0, 'f', 2));
    } else if (status_.state == RunState::kFailed) {
        showInfo(tr("Changed %1; it takes effect at Reset").arg(describeKeys(r.keys)));
    }
}

void MainWindow::onParamsRejected(const ParamsReport& r) {
    if (r.lane == 0) document_.setParams(r.base);
    if (r.lane == params_->lane()) params_->setParams(controller_->params(params_->lane()));  // controls back
    showError(tr("Parameter refused"), r.message);
}

void MainWindow::onRunFailed(const QString& message, double t) {
    status_.state = RunState::kFailed;
    updateRunActions();
    showError(tr("Simulation stopped"),
              tr("The simulation stopped at t = %1 s: %2\n\nThe run is paused and the data up to "
                 "that time stays on screen. Change parameters if needed and press Reset.")
                  .arg(t, 0, 'f', 3)
                  .arg(message));
}

// ---- lanes

QStringList MainWindow::laneTitles() const {
    QStringList names;
    for (int l = 0; l < lanes_; ++l) {
        const std::string& id = l == 0 ? document_.base().id : laneScenario_[static_cast<std::size_t>(l)].id;
        names << QStringLiteral("%1: %2").arg(laneName(l), qstr(id));
    }
    return names;
}

void MainWindow::setLanes(int n) {
    lanes_ = n;
    std::vector<const RunStore*> stores;
    for (int l = 0; l < n; ++l) stores.push_back(&controller_->runStore(l));
    plot_->setStores(stores);
    eventLog_->setStores(stores);
    params_->setLaneCount(n);
    kpi_->setLanes(laneTitles());
    bode_->setLaneCount(n);
    for (int l = 0; l < n; ++l) bode_->setParams(l, controller_->params(l));
    updateLanesMenu();
}

bool MainWindow::addLane(const QString& presetOrFile) {
    if (lanes_ >= kMaxLanes) {
        showError(tr("Lanes"), tr("At most %1 lanes (A, B, C)").arg(kMaxLanes));
        return false;
    }
    Scenario s;
    try {
        const QFileInfo fi(presetOrFile);
        s = fi.exists() ? loadScenarioFile(std::filesystem::path(QFile::encodeName(presetOrFile).toStdString()))
                        : presetById(presetOrFile.toStdString());
        if (s.id.empty()) s.id = fi.completeBaseName().toStdString();
    } catch (const std::exception& e) {
        showError(tr("Lanes"), tr("%1: neither a preset nor a readable scenario: %2")
                                   .arg(presetOrFile, shortMessage(e.what())));
        return false;
    }
    laneScenario_[static_cast<std::size_t>(lanes_)] = s;
    controller_->addLane(s.params);
    showInfo(tr("Lane %1: %2 on lane A's sea; every lane restarts at t = 0")
                 .arg(laneName(lanes_), qstr(s.title)));
    return true;
}

void MainWindow::duplicateLaneA() {
    if (lanes_ >= kMaxLanes) return;
    Scenario s = document_.base();
    s.params = controller_->params(0);
    s.id += " copy";
    laneScenario_[static_cast<std::size_t>(lanes_)] = s;
    controller_->addLane(s.params);
    showInfo(tr("Lane %1: a copy of lane A; edit it with the lane selector of the Parameters dock")
                 .arg(laneName(lanes_)));
}

void MainWindow::removeLane(int lane) {
    if (lane <= 0 || lane >= lanes_) return;
    for (int l = lane; l + 1 < kMaxLanes; ++l) laneScenario_[static_cast<std::size_t>(l)] = laneScenario_[static_cast<std::size_t>(l + 1)];
    controller_->removeLane(lane);
}

bool MainWindow::saveLaneScenario(int lane, const QString& path) {
    if (lane == 0) return saveScenario(path);
    if (lane >= lanes_) return false;
    ScenarioDocument doc;
    doc.setPreset(laneScenario_[static_cast<std::size_t>(lane)]);
    doc.setParams(controller_->params(lane));
    const QString err = doc.save(path);
    if (!err.isEmpty()) {
        showError(tr("Save lane %1").arg(laneName(lane)), err);
        return false;
    }
    showInfo(tr("Lane %1 saved to %2").arg(laneName(lane), path));
    return true;
}

void MainWindow::updateLanesMenu() {
    if (lanesMenu_ == nullptr) return;
    lanesMenu_->clear();
    const bool room = lanes_ < kMaxLanes;
    QAction* dup = lanesMenu_->addAction(tr("&Duplicate A as lane %1").arg(laneName(lanes_)), this, &MainWindow::duplicateLaneA);
    dup->setEnabled(room);
    QMenu* fromPreset = lanesMenu_->addMenu(tr("Lane %1 from &preset").arg(laneName(lanes_)));
    fromPreset->setEnabled(room);
    for (const Scenario& p : presets()) {
        const QString id = qstr(p.id);
        QAction* a = fromPreset->addAction(qstr(p.title));
        connect(a, &QAction::triggered, this, [this, id] { addLane(id); });
    }
    QAction* fromFile = lanesMenu_->addAction(tr("Lane %1 from &file\u2026").arg(laneName(lanes_)), this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Scenario for a new lane"),
                                                          lastDir_.isEmpty() ? QDir::homePath() : lastDir_,
                                                          tr("Scenario files (*.json);;All files (*)"));
        if (!path.isEmpty()) addLane(path);
    });
    fromFile->setEnabled(room);
    lanesMenu_->addSeparator();
    for (int l = 1; l < lanes_; ++l) {
        lanesMenu_->addAction(tr("Save lane %1 scenario as\u2026").arg(laneName(l)), this, [this, l] {
            const QString path = QFileDialog::getSaveFileName(this, tr("Save lane %1").arg(laneName(l)),
                                                              exportBaseName() + QStringLiteral("-lane%1.json").arg(laneName(l)),
                                                              tr("Scenario files (*.json)"));
            if (!path.isEmpty()) saveLaneScenario(l, path);
        });
        lanesMenu_->addAction(tr("&Remove lane %1").arg(laneName(l)), this, [this, l] { removeLane(l); });
    }
}

// ---- messages

void MainWindow::showError(const QString& title, const QString& fullText) {
    // never a megabyte into a label or a message box
    const QString text = shortMessage(fullText);
    lastError_ = text;
    statusBar()->showMessage(text.section(QLatin1Char('\n'), 0, 0), 15000);
    emit errorReported(text);
    if (!options_.interactive) {
        std::fprintf(stderr, "heavelab: %s: %s\n", qPrintable(title), qPrintable(text));
        return;
    }
    // non-modal: never blocks the event loop (tests find and close it)
    auto* box = new QMessageBox(QMessageBox::Warning, title, text, QMessageBox::Ok, this);
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void MainWindow::showInfo(const QString& text) {
    statusBar()->showMessage(shortMessage(text).section(QLatin1Char('\n'), 0, 0), 10000);
}

// ---- scenarios

bool MainWindow::loadPreset(const QString& id) {
    try {
        document_.setPreset(presetById(id.toStdString()));
    } catch (const std::exception& e) {
        showError(tr("Unknown preset"), QString::fromUtf8(e.what()));
        return false;
    }
    controller_->setConsoleScenario(document_.base());
    controller_->loadScenario(document_.params(), document_.events());
    instructor_->setEvents(document_.events());
    kpi_->clear();
    updateTitle();
    showInfo(tr("Preset %1 loaded: %2").arg(id, qstr(document_.base().description)));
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
    document_.setFile(s, path);
    controller_->setConsoleScenario(document_.base());
    controller_->loadScenario(document_.params(), document_.events());
    instructor_->setEvents(document_.events());
    kpi_->clear();
    lastDir_ = QFileInfo(path).absolutePath();
    addRecent(path);
    updateTitle();
    showInfo(tr("Opened %1").arg(path));
    return true;
}

bool MainWindow::saveScenario(const QString& path, const QString& title) {
    const QString err = document_.save(path, title);
    if (!err.isEmpty()) {
        showError(tr("Save scenario"), err);
        return false;
    }
    lastDir_ = QFileInfo(path).absolutePath();
    addRecent(path);
    updateTitle();
    showInfo(tr("Scenario saved to %1").arg(path));
    return true;
}

void MainWindow::updateTitle() {
    setWindowTitle(document_.windowTitle());
    setWindowModified(document_.isModified());
}

// ---- exports

bool MainWindow::finishExport(const QString& what, const QString& path, const QString& err) {
    if (!err.isEmpty()) {
        showError(tr("Export failed"), tr("Could not export the %1: %2").arg(what, err));
        return false;
    }
    lastDir_ = QFileInfo(path).absolutePath();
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
                        ui::exportChartsSvg(*plot_, path, qstr(document_.base().title)));
}

bool MainWindow::exportChartsPdf(const QString& path) {
    plot_->refreshNow();
    return finishExport(tr("charts"), path,
                        ui::exportChartsPdf(*plot_, path, qstr(document_.base().title)));
}

void MainWindow::exportCsv(const QString& path) {
    showInfo(tr("Exporting the run data to %1 \u2026").arg(path));
    csvProgress_->setRange(0, 0);
    csvProgress_->show();
    csvCancel_->show();
    controller_->exportCsv(path);
}

Scenario MainWindow::laneScenario(int lane) const {
    if (lane <= 0 || lane >= lanes_) {
        Scenario s = document_.base();
        s.params = controller_->params(0);
        return s;
    }
    Scenario s = laneScenario_[static_cast<std::size_t>(lane)];
    s.params = controller_->params(lane);
    s.events.clear();
    return s;
}

bool MainWindow::addLaneScenario(const Scenario& s) {
    if (lanes_ >= kMaxLanes) {
        showError(tr("Lanes"), tr("At most %1 lanes (A, B, C)").arg(kMaxLanes));
        return false;
    }
    laneScenario_[static_cast<std::size_t>(lanes_)] = s;
    controller_->addLane(s.params);
    showInfo(tr("Lane %1: %2 on lane A's sea; every lane restarts at t = 0").arg(laneName(lanes_), qstr(s.title)));
    return true;
}

void MainWindow::loadLaneParams(int lane, const Params& p) {
    if (lane < 0 || lane >= lanes_) return;
    controller_->loadParams(lane, p);
}

bool MainWindow::exportReport(const QString& path) {
    plot_->refreshNow();
    // the lanes' KPI runs take about a second on this thread: say so, and show it
    statusBar()->showMessage(tr("Writing the report (re-running each lane to t_end for its KPIs)\u2026"));
    QApplication::setOverrideCursor(Qt::WaitCursor);
    QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);  // paint the message first
    const QString err = writeRunReport(*this, path);
    QApplication::restoreOverrideCursor();
    return finishExport(tr("report"), path, err);
}

QString MainWindow::exportBaseName() const {
    const QString dir = lastDir_.isEmpty() ? QDir::homePath() : lastDir_;
    return dir + QStringLiteral("/heavelab-") + (document_.filePath().isEmpty() ? qstr(document_.base().id) : QFileInfo(document_.filePath()).completeBaseName());
}

void MainWindow::exportDialog(const QString& kind) {
    const QString filters[] = {tr("PNG image (*.png)"), tr("SVG drawing (*.svg)"),
                               tr("PDF document (*.pdf)"), tr("CSV table (*.csv)")};
    const int i = kind == QLatin1String("png") ? 0 : kind == QLatin1String("svg") ? 1
                : kind == QLatin1String("pdf") ? 2 : 3;
    const QString suggested = exportBaseName() + (i == 3 ? QStringLiteral("-run.") : QStringLiteral("-charts.")) + kind;
    const QString path = QFileDialog::getSaveFileName(this, tr("Export"), suggested, filters[i]);
    if (path.isEmpty()) return;
    switch (i) {
        case 0: exportChartsPng(path); break;
        case 1: exportChartsSvg(path); break;
        case 2: exportChartsPdf(path); break;
        default: exportCsv(path); break;
    }
}

void MainWindow::openScenarioDialog() {
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open scenario"), lastDir_.isEmpty() ? QDir::homePath() : lastDir_,
        tr("Scenario files (*.json);;All files (*)"));
    if (!path.isEmpty() && mayDiscardEdits(tr("open %1").arg(QFileInfo(path).fileName()))) openScenario(path);
}

bool MainWindow::mayDiscardEdits(const QString& what) {
    if (!options_.interactive || !document_.isModified()) return true;
    const auto answer = QMessageBox::question(
        this, tr("Unsaved changes"),
        tr("The scenario has unsaved changes (%1). Discard them and %2?")
            .arg((document_.changedKeys() + (document_.eventsModified() ? QStringList{tr("timeline")} : QStringList{}))
                     .join(QStringLiteral(", ")),
                 what),
        QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Cancel);
    return answer == QMessageBox::Discard;
}

void MainWindow::saveScenarioDialog() {
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Save scenario"), exportBaseName() + QStringLiteral(".json"),
        tr("Scenario files (*.json)"));
    if (!path.isEmpty()) saveScenario(path);
}

// ---- settings

void MainWindow::addRecent(const QString& path) {
    const QString abs = QFileInfo(path).absoluteFilePath();
    recent_.removeAll(abs);
    recent_.prepend(abs);
    while (recent_.size() > kMaxRecentFiles) recent_.removeLast();
    updateRecentMenu();
    if (options_.useSettings) QSettings().setValue(QStringLiteral("recentFiles"), recent_);
}

void MainWindow::updateRecentMenu() {
    if (recentMenu_ == nullptr) return;
    recentMenu_->clear();
    for (const QString& path : recent_) {
        QAction* a = recentMenu_->addAction(QFileInfo(path).fileName());
        a->setStatusTip(path);
        a->setToolTip(path);
        connect(a, &QAction::triggered, this, [this, path] {
            if (mayDiscardEdits(tr("open %1").arg(QFileInfo(path).fileName()))) openScenario(path);
        });
    }
    recentMenu_->setEnabled(!recent_.isEmpty());
}

void MainWindow::restoreSettings() {
    QSettings s;
    if (!restoreGeometry(s.value(QStringLiteral("mainWindow/geometry")).toByteArray())) fitDefaultSizeToScreen();
    restoreState(s.value(QStringLiteral("mainWindow/state")).toByteArray());
    recent_ = s.value(QStringLiteral("recentFiles")).toStringList();
    lastDir_ = s.value(QStringLiteral("lastDir")).toString();
    windowBox_->setValue(s.value(QStringLiteral("view/windowSeconds"), 60).toInt());
    kpi_->setPeriods(s.value(QStringLiteral("kpi/periods"), KpiPanel::kDefaultPeriods).toInt());
    plot_->restoreLayout(s);
    updateRecentMenu();
}

// First start (nothing remembered): the default 1600 x 1000 would put the docks off a 1280 x 800
// laptop screen. Keep it inside the screen's available area, less the window manager's frame.
void MainWindow::fitDefaultSizeToScreen() {
    const QScreen* sc = screen();
    if (sc == nullptr) return;
    const QRect avail = sc->availableGeometry();
    constexpr int kFrameWidth = 8, kFrameHeight = 32;  // borders and title bar, typical
    const QSize room(avail.width() - kFrameWidth, avail.height() - kFrameHeight);
    if (width() <= room.width() && height() <= room.height()) return;
    resize(size().boundedTo(room));
    move(avail.topLeft());
}

void MainWindow::saveSettings() {
    QSettings s;
    s.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    s.setValue(QStringLiteral("mainWindow/state"), saveState());
    s.setValue(QStringLiteral("recentFiles"), recent_);
    s.setValue(QStringLiteral("lastDir"), lastDir_);
    s.setValue(QStringLiteral("view/windowSeconds"), windowBox_->value());
    s.setValue(QStringLiteral("kpi/periods"), kpi_->periods());
    plot_->saveLayout(s);
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (options_.useSettings) saveSettings();
    controller_->shutdown();  // stop and join the worker (bounded by one integration chunk)
    e->accept();
}

}  // namespace heavelab::ui
