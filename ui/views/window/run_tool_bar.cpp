#include "ui/views/window/run_tool_bar.h"

#include "ui/session/run_clock.h"

#include <QAction>
#include <QActionGroup>
#include <QComboBox>
#include <QCoreApplication>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QStyle>
#include <QToolButton>

#include <cmath>
#include <iterator>

#include "ui/session/sim_controller.h"
#include "ui/session/sim_worker.h"
#include "ui/views/plot_panel.h"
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

QString speedLabel(const SpeedChoice& s) {
    return QCoreApplication::translate("MainWindow", s.label);
}

}  // namespace

RunToolBar::RunToolBar(SimController& controller, PlotPanel& plot, QWidget* parent)
    : QToolBar(tr("Run"), parent), controller_(controller), plot_(plot) {
    setObjectName(QStringLiteral("runToolBar"));
    QStyle* st = style();
    start_ = new QAction(st->standardIcon(QStyle::SP_MediaPlay), tr("&Start"), this);
    start_->setShortcut(Qt::Key_F5);
    start_->setStatusTip(tr("Run the simulation at the selected speed (F5)"));
    pause_ = new QAction(st->standardIcon(QStyle::SP_MediaPause), tr("&Pause"), this);
    pause_->setShortcut(Qt::Key_F6);
    pause_->setStatusTip(tr("Pause the simulation (F6)"));
    step_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipForward), tr("S&tep"), this);
    step_->setShortcut(Qt::Key_F7);
    step_->setStatusTip(tr("Advance %1 s of simulated time, then pause (F7)").arg(RunClock::kStepSeconds));
    reset_ = new QAction(st->standardIcon(QStyle::SP_MediaSkipBackward), tr("&Reset"), this);
    reset_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    reset_->setStatusTip(tr("Back to t = 0 at the balanced equilibrium (Ctrl+R)"));

    follow_ = new QAction(tr("&Follow live"), this);
    follow_->setIconText(tr("Follow"));
    follow_->setCheckable(true);
    follow_->setChecked(true);
    follow_->setShortcut(Qt::Key_End);
    follow_->setStatusTip(
        tr("Show the latest window of the run (End); wheel/drag on a chart "
           "to zoom or pan into the past"));
    connect(follow_, &QAction::toggled, &plot_, &PlotPanel::setFollowLive);
    connect(&plot_, &PlotPanel::followLiveChanged, follow_, &QAction::setChecked);

    zoomIn_ = new QAction(tr("Zoom &in"), this);
    zoomIn_->setIconText(tr("In"));
    zoomIn_->setToolTip(tr("Zoom in on time (Ctrl++; or the wheel over a chart)"));
    zoomIn_->setShortcut(QKeySequence::ZoomIn);
    connect(zoomIn_, &QAction::triggered, this,
            [this] { plot_.zoom(0.5, 0.5 * (plot_.viewStart() + plot_.viewEnd())); });
    runStart_ = new QAction(tr("Go to the &start of the run"), this);
    runStart_->setShortcut(Qt::Key_Home);
    runStart_->setStatusTip(tr("Show the first window of the run (Home); End follows live again"));
    connect(runStart_, &QAction::triggered, this, [this] { plot_.showRunStart(); });
    zoomOut_ = new QAction(tr("Zoom &out"), this);
    zoomOut_->setIconText(tr("Out"));
    zoomOut_->setToolTip(tr("Zoom out in time (Ctrl+-)"));
    zoomOut_->setShortcut(QKeySequence::ZoomOut);
    connect(zoomOut_, &QAction::triggered, this,
            [this] { plot_.zoom(2.0, 0.5 * (plot_.viewStart() + plot_.viewEnd())); });

    auto* group = new QActionGroup(this);
    for (const SpeedChoice& s : kSpeeds) {
        auto* a = new QAction(speedLabel(s), group);
        a->setCheckable(true);
        a->setChecked(s.factor == controller_.status().speed);
        const double f = s.factor;
        connect(a, &QAction::triggered, this, [this, f] { setSpeed(f); });
        speeds_ << a;
    }

    // compact: everything fits at 1024 px (icons with tooltips for the rarer actions)
    setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    setIconSize(QSize(16, 16));
    addAction(start_);
    addAction(pause_);
    addAction(step_);
    addAction(reset_);
    addSeparator();
    for (QAction* a : {step_, reset_})
        if (auto* b = qobject_cast<QToolButton*>(widgetForAction(a)))
            b->setToolButtonStyle(Qt::ToolButtonIconOnly);
    addWidget(new QLabel(tr(" Speed "), this));
    speedBox_ = new QComboBox(this);
    for (const SpeedChoice& s : kSpeeds) speedBox_->addItem(speedLabel(s));
    speedBox_->setCurrentIndex(1);
    speedBox_->setToolTip(tr("Simulated seconds per wall-clock second"));
    connect(speedBox_, &QComboBox::activated, this, [this](int i) { setSpeed(kSpeeds[i].factor); });
    addWidget(speedBox_);

    addWidget(new QLabel(tr(" Window "), this));
    windowBox_ = new QSpinBox(this);
    windowBox_->setRange(10, 600);
    windowBox_->setValue(60);
    windowBox_->setSuffix(tr(" s"));
    windowBox_->setSingleStep(10);
    windowBox_->setToolTip(tr("Length of the rolling time window shown while following live"));
    connect(windowBox_, &QSpinBox::valueChanged, this,
            [this](int s) { plot_.setWindowSeconds(static_cast<double>(s)); });
    addWidget(windowBox_);

    addWidget(new QLabel(tr(" Stop at "), this));
    stopBox_ = new QDoubleSpinBox(this);
    stopBox_->setRange(0, SimWorker::kOpenEndTime);
    stopBox_->setDecimals(1);
    stopBox_->setSuffix(tr(" s"));
    stopBox_->setSpecialValueText(tr("never"));
    stopBox_->setKeyboardTracking(false);
    stopBox_->setToolTip(
        tr("Pause automatically when the simulated time reaches this value "
           "(e.g. the scenario's t_end)"));
    connect(stopBox_, &QDoubleSpinBox::valueChanged, this,
            [this](double t) { controller_.setStopTime(t > 0 ? t : kNoStopTime); });
    addWidget(stopBox_);
    WheelGuard::protect(this, nullptr);  // the wheel passing over the toolbar changes nothing
    addSeparator();
    addAction(follow_);
    addAction(zoomIn_);
    addAction(zoomOut_);
}

void RunToolBar::setSpeed(double speed) {
    controller_.setSpeed(speed);
    for (int i = 0; i < static_cast<int>(std::size(kSpeeds)); ++i) {
        const bool match = kSpeeds[i].factor == speed;
        speeds_[i]->setChecked(match);
        if (match) {
            const QSignalBlocker b(speedBox_);
            speedBox_->setCurrentIndex(i);
        }
    }
}

void RunToolBar::setStopTime(double t) {
    const QSignalBlocker b(stopBox_);
    stopBox_->setValue(std::isinf(t) ? 0.0 : t);
    controller_.setStopTime(t);
}

int RunToolBar::windowSeconds() const {
    return windowBox_->value();
}
void RunToolBar::setWindowSeconds(int s) {
    windowBox_->setValue(s);
}

void RunToolBar::showStatus(const RunStatus& st) {
    if (!stopBox_->hasFocus()) {
        const QSignalBlocker b(stopBox_);
        stopBox_->setValue(std::isinf(st.stopTime) ? 0.0 : st.stopTime);
    }
    showRunState(st.state);
}

void RunToolBar::showRunState(RunState state) {
    const bool running = state == RunState::kRunning;
    const bool failed = state == RunState::kFailed;
    start_->setEnabled(!running && !failed);
    pause_->setEnabled(running);
    step_->setEnabled(!failed);
}

void RunToolBar::setReplay(bool replay) {
    if (replay) {
        for (QAction* a : {start_, step_, reset_}) a->setEnabled(false);
        return;
    }
    showRunState(controller_.status().state);
    reset_->setEnabled(true);
}

}  // namespace heavelab::ui
