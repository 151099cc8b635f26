#include "ui/views/study/study_job.h"

#include <QMetaObject>
#include <QThread>

#include <algorithm>
#include <cmath>
#include <exception>

namespace heavelab::ui {

unsigned StudyJob::defaultJobs() {
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    return std::max(1u, cores - 1);
}

unsigned StudyJob::allCoresJobs() { return static_cast<unsigned>(std::max(1, QThread::idealThreadCount())); }

StudyJob::StudyJob(QObject* parent) : QObject(parent) {}

StudyJob::~StudyJob() {
    cancel_ = true;
    join();
}

void StudyJob::join() {
    if (thread_.joinable()) thread_.join();
}

bool StudyJob::start(std::size_t total, Work work, unsigned jobs) {
    if (running_) return false;
    join();  // the previous study's thread has ended (finished() came through the queue)
    cancel_ = false;
    running_ = true;
    done_ = 0;
    total_ = total;
    clock_.start();
    thread_ = std::thread([this, work = std::move(work), jobs] {
        study::RunControl control;
        control.jobs = jobs;
        control.cancel = &cancel_;
        control.progress = [this](const study::Progress& p) {
            const std::size_t done = p.done;
            post([this, done] {
                done_ = std::max(done_, done);
                emit progressed(done_, total_);
            });
        };
        QString error;
        try {
            work(control);
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        const bool cancelled = cancel_.load();
        post([this, cancelled, error] {
            running_ = false;
            join();
            emit finished(cancelled, error);
        });
    });
    return true;
}

void StudyJob::cancel() { cancel_ = true; }

double StudyJob::elapsedSeconds() const { return clock_.isValid() ? static_cast<double>(clock_.nsecsElapsed()) * 1e-9 : 0.0; }

double StudyJob::secondsLeft() const {
    if (done_ == 0) return std::nan("");
    return elapsedSeconds() / static_cast<double>(done_) * static_cast<double>(total_ - std::min(done_, total_));
}

void StudyJob::post(std::function<void()> f) {
    QMetaObject::invokeMethod(this, std::move(f), Qt::QueuedConnection);
}

QString progressText(const StudyJob& job) {
    const double left = job.secondsLeft();
    QString text = QObject::tr("%1/%2 cases").arg(job.done()).arg(job.total());
    if (std::isfinite(left) && job.running()) {
        const long s = std::lround(left);
        text += QObject::tr(", %1:%2 left").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
    }
    return text;
}

}  // namespace heavelab::ui
