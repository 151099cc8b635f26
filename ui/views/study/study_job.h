// StudyJob: one sweep or operability study (model/study) running in the background. The work
// function runs on a std::thread of its own and drives the model's case runner (runCases:
// `jobs` threads); its progress and its finished cases come back to the UI thread as queued
// calls, so the views update live. Cancel sets the runner's flag: running cases finish, no new
// one starts, and what finished stays (a partial table). The default job count leaves one core
// to the live simulation and the charts, so the live view keeps real time during a study.
// Destroying a running job cancels it and waits for its cases (at most one case each).
// Thread: created and used on the UI thread; the work runs on its own thread.
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <atomic>
#include <cstddef>
#include <functional>
#include <thread>

#include "model/study/runner.h"

namespace heavelab::ui {

class StudyJob : public QObject {
    Q_OBJECT
public:
    // max(1, cores - 1)
    static unsigned defaultJobs();
    // QThread::idealThreadCount(), at least 1: every core, for a study that runs many cases
    static unsigned allCoresJobs();
    // Runs on the job's thread; throws std::exception for a study that cannot run (reported by
    // finished()). `control` carries the job count, progress and cancel flag for the runner.
    using Work = std::function<void(const study::RunControl& control)>;

    explicit StudyJob(QObject* parent = nullptr);
    ~StudyJob() override;

    // false if a study is already running
    bool start(std::size_t total, Work work, unsigned jobs = defaultJobs());
    void cancel();
    bool running() const { return running_; }
    std::size_t done() const { return done_; }
    std::size_t total() const { return total_; }
    double elapsedSeconds() const;
    // Estimated wall seconds left: elapsed / done x (total - done); NaN before the first case.
    double secondsLeft() const;
    // From the work function: runs f on the UI thread (queued, in order).
    void post(std::function<void()> f);

signals:
    void progressed(std::size_t done, std::size_t total);
    void finished(bool cancelled, const QString& error);

private:
    void join();

    std::thread thread_;
    std::atomic<bool> cancel_{false};
    bool running_ = false;
    std::size_t done_ = 0, total_ = 0;
    QElapsedTimer clock_;
};

// "12/40 cases, 0:35 left" for a progress label.
QString progressText(const StudyJob& job);

}  // namespace heavelab::ui
