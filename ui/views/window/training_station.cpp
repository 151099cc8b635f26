#include "ui/views/window/training_station.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QGuiApplication>
#include <QLabel>
#include <QMenu>
#include <QSignalBlocker>
#include <QSlider>
#include <QStyle>
#include <QToolBar>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

#include "ui/session/scenario_session.h"
#include "ui/session/session_compare.h"
#include "ui/session/session_replay.h"
#include "ui/session/sim_controller.h"
#include "ui/views/console/console_panel.h"
#include "ui/views/console/debrief.h"
#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "ui/views/window/file_menu.h"
#include "ui/views/window/run_tool_bar.h"
#include "ui/views/window/screen_fit.h"
#include "ui/views/window/session_dialogs.h"
#include "ui/views/window/status_line.h"

namespace heavelab::ui {
namespace {

struct ReplaySpeed {
    double factor;
    const char* label;
};
const ReplaySpeed kReplaySpeeds[] = {
    {0.1, "0.1\u00d7"}, {0.5, "0.5\u00d7"}, {1.0, "1\u00d7"},   {2.0, "2\u00d7"},
    {5.0, "5\u00d7"},   {10.0, "10\u00d7"}, {50.0, "50\u00d7"}, {kAsFastAsPossible, "Max"},
};
constexpr int kSliderSteps = 10000;

}  // namespace

TrainingStation::TrainingStation(MainWindow& window, FileMenu& file, QMenu& view)
    : QObject(&window), window_(window), file_(file) {
    SimController& ctl = window_.controller();
    // the console: its own window (the trainee's screen), sized for 1024x700
    consoleWindow_ = new QWidget(&window_, Qt::Window);
    consoleWindow_->setObjectName(QStringLiteral("consoleWindow"));
    consoleWindow_->setWindowTitle(tr("HeaveLab \u2014 Driller's console"));
    console_ = new ConsolePanel(consoleWindow_);
    auto* cl = new QVBoxLayout(consoleWindow_);
    cl->setContentsMargins(0, 0, 0, 0);
    cl->addWidget(console_);
    consoleWindow_->resize(1024, 700);
    connect(console_, &ConsolePanel::actionRequested, this, [this](const ConsoleAction& a) {
        if (!replay_) window_.controller().postConsoleAction(a);
    });
    connect(&ctl, &SimController::consoleReady, this, [this](const ConsoleReport& r) {
        if (!replay_) console_->setReport(r);
    });
    connect(&ctl, &SimController::sessionSaved, this,
            [this](const QString& path, bool ok, const QString& msg) {
                if (ok) {
                    file_.rememberDirOf(path);
                    window_.showInfo(tr("Session saved to %1").arg(path));
                } else {
                    window_.showError(tr("Save session"),
                                      tr("Could not save the session: %1").arg(msg));
                }
                emit window_.sessionSaveFinished(ok, msg);
            });
    ctl.setConsoleScenario(window_.document().base());
    // the briefing follows the scenario of lane A
    connect(&window_.session(), &ScenarioSession::loaded, this, [this](int lane) {
        if (lane == 0 && !replay_) showBriefing(window_.document().base());
    });
    showBriefing(window_.document().base());

    // File: the session entries above Quit; View: the console
    auto* saveS = new QAction(tr("Save sess&ion\u2026"), &file_);
    saveS->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
    saveS->setStatusTip(
        tr("Save this run as a session: scenario, events, the trainee's actions and the record"));
    connect(saveS, &QAction::triggered, this, &TrainingStation::saveSessionDialog);
    auto* openS = new QAction(tr("Open sessio&n\u2026"), &file_);
    openS->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    openS->setStatusTip(
        tr("Replay a saved session: scrub and play back the charts and the console"));
    connect(openS, &QAction::triggered, this, &TrainingStation::openSessionDialog);
    auto* debrief = new QAction(tr("&Debrief\u2026"), &file_);
    debrief->setStatusTip(
        tr("Debrief PDF of the replayed session: score, event timeline, charts around each event"));
    connect(debrief, &QAction::triggered, this, &TrainingStation::debriefDialog);
    auto* compare = new QAction(tr("Co&mpare sessions\u2026"), &file_);
    compare->setStatusTip(
        tr("Two saved sessions of one exercise side by side: score by rule, event and reaction "
           "times"));
    connect(compare, &QAction::triggered, this, &TrainingStation::compareSessionsDialog);
    auto* sep = new QAction(&file_);
    sep->setSeparator(true);
    for (QAction* a : {sep, saveS, openS, compare, debrief})
        file_.insertAction(file_.sessionPlace(), a);
    QAction* show = view.addAction(tr("&Driller's console"), this, &TrainingStation::showConsole);
    show->setShortcut(Qt::Key_F9);
    show->setStatusTip(
        tr("The driller's console: hook load, WOB indicator vs true bit load, stroke, alarms, "
           "controls, score (F9)"));
    buildReplayBar();
}

TrainingStation::~TrainingStation() = default;

void TrainingStation::buildReplayBar() {
    // hidden while live
    replayBar_ = new QToolBar(tr("Replay"), &window_);
    replayBar_->setObjectName(QStringLiteral("replayToolBar"));
    window_.addToolBarBreak();
    window_.addToolBar(replayBar_);
    play_ = replayBar_->addAction(window_.style()->standardIcon(QStyle::SP_MediaPlay), tr("Play"));
    play_->setToolTip(tr("Play the session back / pause"));
    connect(play_, &QAction::triggered, this, [this] {
        if (!replay_) return;
        if (replay_->playing())
            replay_->pause();
        else
            replay_->play();
    });
    replaySlider_ = new QSlider(Qt::Horizontal, replayBar_);
    replaySlider_->setObjectName(QStringLiteral("replaySlider"));
    replaySlider_->setRange(0, kSliderSteps);
    replaySlider_->setMinimumWidth(240);
    replaySlider_->setToolTip(tr("Scrub through the session"));
    connect(replaySlider_, &QSlider::valueChanged, this, [this](int v) {
        if (replay_ && replaySlider_->isSliderDown())
            replay_->seek(replay_->duration() * static_cast<double>(v) / kSliderSteps);
    });
    connect(replaySlider_, &QSlider::actionTriggered, this, [this](int) {
        if (replay_ && !replaySlider_->isSliderDown())
            replay_->seek(replay_->duration() *
                          static_cast<double>(replaySlider_->sliderPosition()) / kSliderSteps);
    });
    replayBar_->addWidget(replaySlider_);
    replayTime_ = new QLabel(replayBar_);
    replayTime_->setMinimumWidth(120);
    replayBar_->addWidget(replayTime_);
    replaySpeed_ = new QComboBox(replayBar_);
    replaySpeed_->setObjectName(QStringLiteral("replaySpeed"));
    for (const ReplaySpeed& s : kReplaySpeeds) replaySpeed_->addItem(QString::fromUtf8(s.label));
    replaySpeed_->setCurrentIndex(2);
    replaySpeed_->setToolTip(tr("Playback speed"));
    connect(replaySpeed_, &QComboBox::activated, this, [this](int i) {
        if (replay_) replay_->setSpeed(kReplaySpeeds[i].factor);
    });
    replayBar_->addWidget(replaySpeed_);
    QAction* live = replayBar_->addAction(tr("Back to live"));
    live->setToolTip(tr("Close the replay; the live run is as it was"));
    connect(live, &QAction::triggered, this, &TrainingStation::leaveReplay);
    replayBar_->hide();
}

void TrainingStation::showBriefing(const Scenario& s) {
    const Briefing b = exerciseBriefing(s);
    console_->setBriefing(b.objective, b.watch, s.params[P::t_end]);
}

void TrainingStation::showConsole() {
    // sized for 1024x700: on a smaller screen, or where its title bar on top of its 700 px
    // would hang off the screen, it is moved and if need be shrunk to the work area
    fitToAvailableGeometry(*consoleWindow_);
    consoleWindow_->show();
    consoleWindow_->raise();
    consoleWindow_->activateWindow();
}

void TrainingStation::saveSession(const QString& path) {
    if (replay_) {
        // re-save the replayed session as it is (e.g. under a new name)
        try {
            saveSessionFile(replay_->data(),
                            std::filesystem::path(QFile::encodeName(path).toStdString()));
        } catch (const std::exception& e) {
            window_.showError(
                tr("Save session"),
                tr("Could not save the session: %1").arg(QString::fromUtf8(e.what())));
            emit window_.sessionSaveFinished(false, QString::fromUtf8(e.what()));
            return;
        }
        window_.showInfo(tr("Session saved to %1").arg(path));
        emit window_.sessionSaveFinished(true, {});
        return;
    }
    window_.showInfo(tr("Saving the session to %1 \u2026").arg(path));
    window_.controller().saveSession(path, window_.document().base(), people_);
}

bool TrainingStation::openSession(const QString& path) {
    SessionData session;
    try {
        session = loadSessionFile(std::filesystem::path(QFile::encodeName(path).toStdString()));
    } catch (const std::exception& e) {
        window_.showError(tr("Open session"), QString::fromUtf8(e.what()));
        return false;
    }
    if (session.rows < 1) {
        window_.showError(tr("Open session"),
                          tr("%1: the session has no samples").arg(QFileInfo(path).fileName()));
        return false;
    }
    leaveReplay();
    SimController& ctl = window_.controller();
    ctl.pause();
    const QString dir = ctl.recordDirectory() + QStringLiteral("/replay-%1").arg(++replayCount_);
    replay_ = std::make_unique<SessionReplay>(std::move(session), dir);
    replayPath_ = path;
    SessionReplay* r = replay_.get();
    PlotPanel* plot = window_.plotPanel();
    plot->setStores({&r->store()});
    plot->setFollowLive(true);
    connect(r, &SessionReplay::batchReady, plot, &PlotPanel::onBatch);
    connect(r, &SessionReplay::consoleReady, console_, &ConsolePanel::setReport);
    connect(r, &SessionReplay::cursorChanged, this, &TrainingStation::updateReplayBar);
    connect(r, &SessionReplay::playingChanged, this, [this](bool playing) {
        play_->setIcon(
            window_.style()->standardIcon(playing ? QStyle::SP_MediaPause : QStyle::SP_MediaPlay));
        play_->setText(playing ? tr("Pause") : tr("Play"));
        updateReplayBar(replay_->cursor());
    });
    r->setSpeed(kReplaySpeeds[std::max(0, replaySpeed_->currentIndex())].factor);
    console_->clear();
    console_->setReplay(true);
    showBriefing(r->data().scenario);
    replayBar_->show();
    window_.runToolBar()->setReplay(true);
    r->seek(r->duration());  // the whole session on screen first; scrub or play from there
    plot->refreshNow();
    if (!r->error().isEmpty()) window_.showError(tr("Open session"), r->error());
    file_.rememberDirOf(path);
    const std::string& title =
        r->data().scenario.title.empty() ? r->data().scenario.id : r->data().scenario.title;
    window_.showInfo(tr("Replaying %1: %2, %3 s%4")
                         .arg(QFileInfo(path).fileName(), QString::fromStdString(title))
                         .arg(r->duration(), 0, 'f', 1)
                         .arg(r->data().exactRerun()
                                  ? QString()
                                  : tr(" (with live edits: a re-run is close, not exact)")));
    replayFile_ = QFileInfo(path).fileName();
    window_.updateTitle();  // names the replayed session (MainWindow::updateTitle)
    return true;
}

void TrainingStation::leaveReplay() {
    if (!replay_) return;
    replay_->pause();
    // the live stores back on the charts, then the replay (and its record) goes
    window_.showLanes(window_.controller().laneCount());
    window_.plotPanel()->setFollowLive(true);
    replay_.reset();
    QDir(window_.controller().recordDirectory() + QStringLiteral("/replay-%1").arg(replayCount_))
        .removeRecursively();
    console_->setReplay(false);
    console_->clear();
    showBriefing(window_.document().base());
    console_->setReport(window_.controller().lastConsole());
    replayBar_->hide();
    window_.statusLine()->endReplay();
    window_.runToolBar()->setReplay(false);
    window_.updateTitle();
    window_.plotPanel()->refreshNow();
}

void TrainingStation::updateReplayBar(double t) {
    if (!replay_) return;
    const double d = replay_->duration();
    if (!replaySlider_->isSliderDown()) {
        const QSignalBlocker b(replaySlider_);
        replaySlider_->setValue(d > 0 ? static_cast<int>(std::lround(t / d * kSliderSteps)) : 0);
    }
    replayTime_->setText(tr("t = %1 / %2 s").arg(t, 0, 'f', 1).arg(d, 0, 'f', 1));
    window_.statusLine()->showReplay(t, replay_->playing());
}

bool TrainingStation::writeDebrief(const QString& path) {
    if (!replay_) {
        window_.showError(tr("Debrief"), tr("Open a session first (File \u2192 Open "
                                            "session\u2026); the debrief is of a saved session"));
        return false;
    }
    replay_->pause();
    replay_->seek(replay_->duration());  // the charts read the whole record
    const QString err = writeDebriefPdf(*replay_, path, {replayPath_});
    if (!err.isEmpty()) {
        window_.showError(tr("Debrief"), tr("Could not write the debrief: %1").arg(err));
        return false;
    }
    file_.rememberDirOf(path);
    window_.showInfo(tr("Debrief saved to %1").arg(path));
    return true;
}

void TrainingStation::saveSessionDialog() {
    const QString path = QFileDialog::getSaveFileName(
        &window_, tr("Save session"), file_.exportBaseName() + QStringLiteral(".hlsession"),
        tr("HeaveLab sessions (*.hlsession);;All files (*)"));
    if (!path.isEmpty()) saveSession(path);
}

void TrainingStation::openSessionDialog() {
    const QString path =
        QFileDialog::getOpenFileName(&window_, tr("Open session"), file_.dialogDir(),
                                     tr("HeaveLab sessions (*.hlsession);;All files (*)"));
    if (!path.isEmpty()) openSession(path);
}

void TrainingStation::debriefDialog() {
    if (!replay_) {
        window_.showError(tr("Debrief"), tr("Open a session first (File \u2192 Open "
                                            "session\u2026); the debrief is of a saved session"));
        return;
    }
    const QString base = QFileInfo(replayPath_).absolutePath() + QLatin1Char('/') +
                         QFileInfo(replayPath_).completeBaseName();
    const QString path = QFileDialog::getSaveFileName(
        &window_, tr("Debrief"), base + QStringLiteral("-debrief.pdf"), tr("PDF document (*.pdf)"));
    if (!path.isEmpty()) writeDebrief(path);
}

void TrainingStation::askSessionPeople(const Scenario& exercise) {
    const QString platform = QGuiApplication::platformName();
    if (!window_.options().interactive ||
        (!asksOffscreen_ && (platform == QLatin1String("offscreen") || platform == QLatin1String("minimal"))))
        return;
    SimController& ctl = window_.controller();
    const bool wasRunning = ctl.isRunning();
    if (wasRunning) ctl.pause();
    heavelab::ui::askSessionPeople(&window_, exercise, people_);
    if (wasRunning) ctl.start();
}

bool TrainingStation::compareSessions(const QString& pathA, const QString& pathB) {
    try {
        const SessionData a =
            loadSessionFile(std::filesystem::path(QFile::encodeName(pathA).toStdString()));
        const SessionData b =
            loadSessionFile(std::filesystem::path(QFile::encodeName(pathB).toStdString()));
        showSessionComparison(&window_, heavelab::ui::compareSessions(a, b),
                              QFileInfo(pathA).fileName(), QFileInfo(pathB).fileName());
    } catch (const std::exception& e) {
        window_.showError(tr("Compare sessions"), QString::fromUtf8(e.what()));
        return false;
    }
    file_.rememberDirOf(pathB);
    return true;
}

void TrainingStation::compareSessionsDialog() {
    const QString filter = tr("HeaveLab sessions (*.hlsession);;All files (*)");
    const QString a = QFileDialog::getOpenFileName(&window_, tr("Compare sessions: session A"),
                                                   file_.dialogDir(), filter);
    if (a.isEmpty()) return;
    const QString b = QFileDialog::getOpenFileName(&window_, tr("Compare sessions: session B"),
                                                   QFileInfo(a).absolutePath(), filter);
    if (!b.isEmpty()) compareSessions(a, b);
}

}  // namespace heavelab::ui
