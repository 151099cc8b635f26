// HeadlessRun: `heavelab --preset ID --run-for SECONDS --screenshot FILE.png`. Loads the
// preset, runs it as fast as possible to the given simulated time, lets the charts and KPIs
// catch up, saves the whole window (QWidget::grab) and reports an exit code through finished().
// Works with QT_QPA_PLATFORM=offscreen. Thread: UI thread.
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>

namespace heavelab::ui {

class MainWindow;

class HeadlessRun : public QObject {
    Q_OBJECT
public:
    // watchdog: give up after this many wall seconds (plus runFor / 200)
    static constexpr int kWatchdogSeconds = 60;

    HeadlessRun(MainWindow& window, double runFor, QString screenshotPath, QObject* parent = nullptr);
    void begin();

signals:
    void finished(int exitCode);

private:
    void capture(int exitCode);

    MainWindow& window_;
    double runFor_;
    QString path_;
    QTimer watchdog_;
    bool done_ = false;
};

}  // namespace heavelab::ui
