// StatusLine: the permanent widgets of the window's status bar — plausibility warnings, run
// state, simulated time (with the solver's counters), real-time factor, the run record's size,
// and progress + Cancel for the two background jobs (CSV export, the report's KPI runs).
// Everything shown comes from the SimController's status or the jobs' progress.
// Thread: UI thread only.
#pragma once

#include <QObject>

#include "ui/session/session_types.h"

class QLabel;
class QProgressBar;
class QStatusBar;
class QToolButton;

namespace heavelab::ui {

class RunStore;

class StatusLine : public QObject {
    Q_OBJECT
  public:
    explicit StatusLine(QStatusBar& bar);

    // recordA: lane A's store (where the charts start once the record was trimmed).
    void showStatus(const RunStatus& st, const RunStore& recordA);
    // A session replay: its time and whether it plays stand where the live run's are, until
    // endReplay() (the live run's status then shows again at its next report).
    void showReplay(double t, bool playing);
    void endReplay() { replay_ = false; }
    // A job's progress: fraction in [0, 1], or < 0 for "busy, share unknown".
    void showCsvProgress(double fraction);
    void hideCsvProgress();
    void showReportProgress(double fraction);
    void hideReportProgress();

  signals:
    void csvCancelRequested();
    void reportCancelRequested();
    void notice(const QString& text);  // a message for the status bar's transient text

  private:
    void showWarning(const QString& text);  // elided to the label's width, whole in the tooltip

    QStatusBar& bar_;
    QLabel* warning_ = nullptr;
    QLabel* state_ = nullptr;
    QLabel* time_ = nullptr;
    QLabel* rtf_ = nullptr;
    QLabel* record_ = nullptr;
    QProgressBar* csvProgress_ = nullptr;
    QToolButton* csvCancel_ = nullptr;
    QProgressBar* reportProgress_ = nullptr;
    QToolButton* reportCancel_ = nullptr;
    bool trimAnnounced_ = false;
    bool replay_ = false;  // a replay's time and state are shown  // the record's size cap was announced once per run
};

}  // namespace heavelab::ui
