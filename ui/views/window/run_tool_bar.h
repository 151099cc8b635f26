// RunToolBar: the "Run" toolbar and the actions the Run and View menus share with it —
// start / pause / step / reset, the speed (actions and combo box), the rolling window, the stop
// time, follow live, zoom and go-to-start. It shows what the SimController reports (state,
// speed, stop time) and keeps none of it.
// Thread: UI thread only.
#pragma once

#include <QList>
#include <QToolBar>

#include "ui/session/session_types.h"

class QAction;
class QComboBox;
class QDoubleSpinBox;
class QSpinBox;

namespace heavelab::ui {

class PlotPanel;
class SimController;

class RunToolBar : public QToolBar {
    Q_OBJECT
  public:
    RunToolBar(SimController& controller, PlotPanel& plot, QWidget* parent = nullptr);

    QAction* startAction() const { return start_; }
    QAction* pauseAction() const { return pause_; }
    QAction* stepAction() const { return step_; }
    QAction* resetAction() const { return reset_; }
    const QList<QAction*>& speedActions() const { return speeds_; }
    // View menu: follow live, go to the start, zoom in, zoom out
    QList<QAction*> viewActions() const { return {follow_, runStart_, zoomIn_, zoomOut_}; }

    void setSpeed(double speed);  // 0.1, 1, 10 or kAsFastAsPossible
    void setStopTime(double t);   // kNoStopTime = never
    int windowSeconds() const;
    void setWindowSeconds(int s);
    // The controller's status (stop time unless being edited) and the run actions for a state.
    void showStatus(const RunStatus& st);
    void showRunState(RunState state);
    // A replayed session: nothing to start, step or reset.
    void setReplay(bool replay);

  private:
    SimController& controller_;
    PlotPanel& plot_;
    QAction* start_ = nullptr;
    QAction* pause_ = nullptr;
    QAction* step_ = nullptr;
    QAction* reset_ = nullptr;
    QAction* follow_ = nullptr;
    QAction* zoomIn_ = nullptr;
    QAction* zoomOut_ = nullptr;
    QAction* runStart_ = nullptr;
    QList<QAction*> speeds_;
    QComboBox* speedBox_ = nullptr;
    QSpinBox* windowBox_ = nullptr;
    QDoubleSpinBox* stopBox_ = nullptr;
};

}  // namespace heavelab::ui
