#include "ui/views/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QScrollArea>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>

#include <algorithm>
#include <cstdio>
#include <exception>

#include "ui/session/messages.h"
#include "ui/session/scenario_session.h"
#include "ui/session/session_replay.h"
#include "ui/session/sim_controller.h"
#include "ui/views/bode_panel.h"
#include "ui/views/spectrum_panel.h"
#include "ui/views/event_log_panel.h"
#include "ui/views/kpi_panel.h"
#include "ui/views/parameter_panel.h"
#include "ui/views/plot_panel.h"
#include "ui/views/report/report_export.h"
#include "ui/views/study/study_tabs.h"
#include "ui/views/wheel_guard.h"
#include "ui/views/window/file_menu.h"
#include "ui/views/window/instructor_station.h"
#include "ui/views/window/lanes_menu.h"
#include "ui/views/window/run_tool_bar.h"
#include "ui/views/window/status_line.h"
#include "ui/views/window/training_station.h"
#include "ui/views/unit_choice.h"

namespace heavelab::ui {
namespace {

// Lane A at start-up: preset A1, or the defaults if it cannot be read.
ScenarioDocument firstDocument() {
    ScenarioDocument doc;
    try {
        doc.setPreset(presetById("A1"));
    } catch (const std::exception&) {
        // the defaults document stays
    }
    return doc;
}

}  // namespace

MainWindow::MainWindow() : MainWindow(Options{}) {}

MainWindow::MainWindow(const Options& options, QWidget* parent) : QMainWindow(parent), options_(options) {
    setObjectName(QStringLiteral("HeaveLabMainWindow"));
    const ScenarioDocument first = firstDocument();
    controller_ = std::make_unique<SimController>(first.params(), nullptr, options_.recordBase);
    session_ = std::make_unique<ScenarioSession>(*controller_, first);

    plot_ = new PlotPanel(this);
    plot_->setStore(&controller_->runStore());
    bode_ = new BodePanel(this);
    spectrum_ = new SpectrumPanel(this);
    spectrum_->setStores({&controller_->runStore()});
    spectrum_->setParams(0, first.params());
    tabs_ = new QTabWidget(this);
    tabs_->setObjectName(QStringLiteral("centralTabs"));
    tabs_->setDocumentMode(true);
    tabs_->addTab(plot_, tr("Time series"));
    tabs_->addTab(spectrum_, tr("Spectrum"));
    tabs_->setTabToolTip(tabs_->indexOf(spectrum_), tr("Welch power spectral density of a recorded signal per lane, "
                                                       "with the peak statistics of bit load and rope load"));
    tabs_->addTab(bode_, tr("Frequency response"));
    tabs_->setTabToolTip(tabs_->indexOf(bode_), tr("Small-signal response from heave or seal force to bit load, rope load "
                               "and stroke; follows every edit"));
    setCentralWidget(tabs_);
    addStudyTabs(*this);  // Sweep, Operability (ui/views/study)

    toolBar_ = new RunToolBar(*controller_, *plot_, this);
    connect(toolBar_->startAction(), &QAction::triggered, this, &MainWindow::start);
    connect(toolBar_->pauseAction(), &QAction::triggered, this, &MainWindow::pause);
    connect(toolBar_->stepAction(), &QAction::triggered, this, &MainWindow::step);
    connect(toolBar_->resetAction(), &QAction::triggered, this, &MainWindow::reset);
    buildMenus();
    addToolBar(toolBar_);
    buildDocks();
    statusLine_ = new StatusLine(*statusBar());
    auto* view = menuBar()->findChild<QMenu*>(QStringLiteral("viewMenu"));
    instructor_ = new InstructorStation(*this, *view, menuBar()->findChild<QMenu*>(QStringLiteral("helpMenu")));
    connectController();
    training_ = new TrainingStation(*this, *fileMenu_, *view);
    report_ = new ReportExport(*this);
    connectJobs();
    connect(session_.get(), &ScenarioSession::loaded, this, &MainWindow::onScenarioLoaded);
    resize(1600, 1000);
    if (options_.useSettings) restoreSettings();
    updateTitle();
    toolBar_->showRunState(controller_->status().state);
}

MainWindow::~MainWindow() {
    // join the worker before the widgets it reports to go away
    controller_->shutdown();
}

// ---- construction

void MainWindow::buildMenus() {
    fileMenu_ = new FileMenu(*this);
    menuBar()->addMenu(fileMenu_);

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
    run->addActions({toolBar_->startAction(), toolBar_->pauseAction(), toolBar_->stepAction(), toolBar_->resetAction()});
    run->addSeparator();
    run->addMenu(tr("Speed"))->addActions(toolBar_->speedActions());

    lanesMenu_ = new LanesMenu(*this, *fileMenu_);
    menuBar()->addMenu(lanesMenu_);

    QMenu* view = menuBar()->addMenu(tr("&View"));
    view->setObjectName(QStringLiteral("viewMenu"));
    view->addActions(toolBar_->viewActions());
    view->addAction(tr("Reset chart &layout"), this, [this] { plot_->resetLayout(); });
    view->addMenu(UnitChoice::instance().makeMenu(view));
    view->addSeparator();

    QMenu* help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("helpMenu"));
    help->addAction(tr("&About HeaveLab"), this, [this] {
        QMessageBox::about(this, tr("About HeaveLab"),
                           tr("<b>HeaveLab</b> %1<br>Drill string with active heave compensation "
                              "and impedance sub (Hatleskog &amp; Dunnigan model).<br>Qt %2, "
                              "SUNDIALS CVODE.")
                               .arg(QApplication::applicationVersion(), QString::fromLatin1(qVersion())));
    });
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
    pd->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable | QDockWidget::DockWidgetClosable);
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
    connect(params_, &ParameterPanel::editRequested, this,
            [this](int lane, P id, double v) { controller_->postEdit(lane, id, v); });
    connect(params_, &ParameterPanel::message, this, &MainWindow::showInfo);
    connect(kpi_, &KpiPanel::periodsChanged, this, [this](int n) { controller_->setKpiPeriods(static_cast<double>(n)); });
    connect(kpi_, &KpiPanel::modeChanged, this, [this](KpiMode m) { controller_->setKpiMode(m); });
    // with lanes the table is wider: the right docks widen so that B - A shows without scrolling,
    // up to 40 % of the window
    connect(kpi_, &KpiPanel::widthWanted, this, [this, kd](int want) {
        if (kd->isFloating() || !kd->isVisible() || kd->widget()->width() >= want) return;
        const int extra = kd->width() - kd->widget()->width();
        resizeDocks({kd}, {std::min(want + extra, width() * 2 / 5)}, Qt::Horizontal);
    });
    WheelGuard::protect(kpi_, nullptr);
}

void MainWindow::connectController() {
    SimController* c = controller_.get();
    connect(c, &SimController::batchReady, this, &MainWindow::onBatch);
    connect(c, &SimController::statusChanged, this, &MainWindow::onStatus);
    connect(c, &SimController::kpiReady, this, &MainWindow::onKpi);
    connect(c, &SimController::paramsApplied, this, &MainWindow::onParamsApplied);
    connect(c, &SimController::paramsRejected, this, &MainWindow::onParamsRejected);
    connect(c, &SimController::runFailed, this, &MainWindow::onRunFailed);
    connect(c, &SimController::stopTimeReached, this,
            [this](double t) {
                if (t >= controller_->status().exerciseEnd - 1e-6)
                    showInfo(tr("Exercise over at t = %1 s: the score is final").arg(t, 0, 'f', 1));
                else
                    showInfo(tr("Paused at the stop time t = %1 s").arg(t, 0, 'f', 3));
            });
    connect(statusLine_, &StatusLine::notice, this, &MainWindow::showInfo);
    controller_->setKpiPeriods(kpi_->periods());
    controller_->setKpiMode(kpi_->mode());
}

void MainWindow::connectJobs() {
    connect(controller_.get(), &SimController::csvProgress, this, [this](long done, long total) {
        statusLine_->showCsvProgress(total > 0 ? static_cast<double>(done) / static_cast<double>(total) : 0.0);
    });
    connect(statusLine_, &StatusLine::csvCancelRequested, controller_.get(), &SimController::cancelCsvExport);
    connect(controller_.get(), &SimController::csvExported, this, [this](const QString& path, bool ok, const QString& message) {
        statusLine_->hideCsvProgress();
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
    connect(report_, &ReportExport::progress, statusLine_, &StatusLine::showReportProgress);
    connect(statusLine_, &StatusLine::reportCancelRequested, this, &MainWindow::cancelReport);
    connect(report_, &ReportExport::finished, this, [this](const QString& path, bool ok, const QString& message) {
        statusLine_->hideReportProgress();
        if (!ok && message == QLatin1String("cancelled")) showInfo(tr("Report cancelled; nothing was written"));
        else finishExport(tr("report"), path, message);
        emit reportFinished(ok, message);
    });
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
void MainWindow::setSpeed(double speed) { toolBar_->setSpeed(speed); }
double MainWindow::speed() const { return controller_->status().speed; }
void MainWindow::setStopTime(double t) { toolBar_->setStopTime(t); }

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

void MainWindow::updateTitle() {
    // a replay shows the saved session, not the live scenario underneath it
    if (const SessionReplay* r = replay()) {
        const Scenario& sc = r->data().scenario;
        setWindowTitle(tr("HeaveLab \u2014 replay of %1: %2")
                           .arg(training_->replayFileName(), QString::fromStdString(sc.title.empty() ? sc.id : sc.title)));
        setWindowModified(false);
        return;
    }
    setWindowTitle(document().windowTitle());
    setWindowModified(document().isModified());
}

// ---- settings

void MainWindow::restoreSettings() {
    QSettings s;
    // a geometry saved on a larger screen (or grown by a long message) is fitted to this one
    restoreGeometry(s.value(QStringLiteral("mainWindow/geometry")).toByteArray());
    fitToScreen();
    restoreState(s.value(QStringLiteral("mainWindow/state")).toByteArray());
    fileMenu_->setRecentFiles(s.value(QStringLiteral("recentFiles")).toStringList());
    fileMenu_->setLastDir(s.value(QStringLiteral("lastDir")).toString());
    toolBar_->setWindowSeconds(s.value(QStringLiteral("view/windowSeconds"), 60).toInt());
    kpi_->setPeriods(s.value(QStringLiteral("kpi/periods"), KpiPanel::kDefaultPeriods).toInt());
    UnitChoice::instance().restore(s);
    plot_->restoreLayout(s);
}

void MainWindow::saveSettings() {
    QSettings s;
    s.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    s.setValue(QStringLiteral("mainWindow/state"), saveState());
    s.setValue(QStringLiteral("recentFiles"), fileMenu_->recentFiles());
    s.setValue(QStringLiteral("lastDir"), fileMenu_->lastDir());
    s.setValue(QStringLiteral("view/windowSeconds"), toolBar_->windowSeconds());
    s.setValue(QStringLiteral("kpi/periods"), kpi_->periods());
    UnitChoice::instance().save(s);
    plot_->saveLayout(s);
}

void MainWindow::closeEvent(QCloseEvent* e) {
    if (!mayDiscardEdits(tr("quit"))) {
        e->ignore();
        return;
    }
    if (options_.useSettings) saveSettings();
    report_->cancel();
    controller_->shutdown();  // stop and join the worker (bounded by one integration chunk)
    e->accept();
}

}  // namespace heavelab::ui
