// HeadlessRun: the real window run to a stop time, then exit —
//   heavelab --preset ID --run-for S --quit [--speed max]        (time the live speed)
//   heavelab --preset ID --run-for S --screenshot FILE.png        (also saves the window)
//   heavelab --preset ID --run-for S --report FILE.pdf            (also writes the PDF report)
// Loads nothing itself: the window has its scenario already. Starts the run at the given speed,
// lets the charts and KPIs catch up when the stop time is reached, optionally saves the whole
// window (QWidget::grab), prints the simulated and wall time and reports an exit code through
// finished() (0 reached, 1 solver failure, 2 screenshot or report not written, 3 watchdog).
// Works with QT_QPA_PLATFORM=offscreen and under a real X server alike. Thread: UI thread.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>

class QPixmap;

namespace heavelab::ui {

class MainWindow;

// Saves shot as PNG at path through the model's atomic writer (OutputFile): an empty string, or
// a one-line error naming the path and the system's reason.
QString writeScreenshot(const QPixmap& shot, const QString& path);

class HeadlessRun : public QObject {
    Q_OBJECT
public:
    // watchdog: give up after this many wall seconds plus runFor / 100 (and runFor / speed)
    static constexpr int kWatchdogSeconds = 60;

    HeadlessRun(MainWindow& window, double runFor, QString screenshotPath, double speed,
                QObject* parent = nullptr);
    void begin();
    void setReportPath(const QString& path) { reportPath_ = path; }

signals:
    void finished(int exitCode);

private:
    void capture(int exitCode);
    void finish(int exitCode);

    MainWindow& window_;
    double runFor_;
    QString path_;
    QString reportPath_;
    double speed_;
    QTimer watchdog_;
    QElapsedTimer wall_;
    qint64 stopNs_ = 0;  // wall time when the stop time was reached
    bool done_ = false;
};

}  // namespace heavelab::ui
