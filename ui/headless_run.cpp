#include "ui/headless_run.h"

#include <QPixmap>

#include <cstdio>

#include "ui/main_window.h"
#include "ui/plot_panel.h"
#include "ui/sim_controller.h"

namespace heavelab::ui {

HeadlessRun::HeadlessRun(MainWindow& window, double runFor, QString screenshotPath, QObject* parent)
    : QObject(parent), window_(window), runFor_(runFor), path_(std::move(screenshotPath)) {
    watchdog_.setSingleShot(true);
    connect(&watchdog_, &QTimer::timeout, this, [this] {
        std::fprintf(stderr, "heavelab: the run did not reach t = %g s in time\n", runFor_);
        capture(3);
    });
    connect(&window_.controller(), &SimController::stopTimeReached, this, [this](double) {
        // let the last batch, status and KPIs be painted before grabbing
        QTimer::singleShot(3 * PlotPanel::kRefreshIntervalMs, this, [this] { capture(0); });
    });
    connect(&window_.controller(), &SimController::runFailed, this, [this](const QString&, double) {
        QTimer::singleShot(3 * PlotPanel::kRefreshIntervalMs, this, [this] { capture(1); });
    });
}

void HeadlessRun::begin() {
    window_.setStopTime(runFor_);
    window_.setSpeed(kAsFastAsPossible);
    window_.start();
    watchdog_.start(static_cast<int>((kWatchdogSeconds + runFor_ / 200.0) * 1000.0));
}

void HeadlessRun::capture(int exitCode) {
    if (done_) return;
    done_ = true;
    watchdog_.stop();
    window_.plotPanel()->refreshNow();
    const QPixmap shot = window_.grab();
    if (!shot.save(path_, "PNG")) {
        std::fprintf(stderr, "heavelab: cannot write the screenshot %s\n", qPrintable(path_));
        exitCode = 2;
    } else {
        std::fprintf(stdout, "heavelab: t = %.3f s, screenshot %s (%dx%d)\n",
                     window_.controller().status().simTime, qPrintable(path_), shot.width(),
                     shot.height());
    }
    emit finished(exitCode);
}

}  // namespace heavelab::ui
