#include "ui/views/headless_run.h"

#include <QBuffer>
#include <QFile>
#include <QPixmap>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string_view>

#include "model/util/output_file.h"
#include "ui/views/main_window.h"
#include "ui/views/plot_panel.h"
#include "ui/views/report/report_export.h"
#include "ui/session/sim_controller.h"

namespace heavelab::ui {

HeadlessRun::HeadlessRun(MainWindow& window, double runFor, QString screenshotPath, double speed,
                         QObject* parent)
    : QObject(parent), window_(window), runFor_(runFor), path_(std::move(screenshotPath)), speed_(speed) {
    watchdog_.setSingleShot(true);
    connect(&watchdog_, &QTimer::timeout, this, [this] {
        std::fprintf(stderr, "heavelab: the run did not reach t = %g s in time\n", runFor_);
        capture(3);
    });
    connect(&window_.controller(), &SimController::stopTimeReached, this, [this](double) {
        stopNs_ = wall_.nsecsElapsed();
        // let the last batch, status and KPIs be painted before grabbing
        QTimer::singleShot(3 * PlotPanel::kRefreshIntervalMs, this, [this] { capture(0); });
    });
    connect(&window_.controller(), &SimController::runFailed, this, [this](const QString&, double) {
        QTimer::singleShot(3 * PlotPanel::kRefreshIntervalMs, this, [this] { capture(1); });
    });
}

void HeadlessRun::begin() {
    window_.setStopTime(runFor_);
    window_.setSpeed(speed_);
    window_.start();
    wall_.start();
    const double paced = std::isinf(speed_) ? runFor_ / 100.0 : runFor_ / speed_;
    // a QTimer takes int milliseconds (24.8 days at most): a longer run has no watchdog
    const double ms = (kWatchdogSeconds + paced) * 1000.0;
    if (ms < static_cast<double>(std::numeric_limits<int>::max())) watchdog_.start(static_cast<int>(ms));
}

QString writeScreenshot(const QPixmap& shot, const QString& path) {
    QByteArray png;
    QBuffer buffer(&png);
    buffer.open(QIODevice::WriteOnly);
    if (shot.isNull() || !shot.save(&buffer, "PNG"))
        return QStringLiteral("cannot write the screenshot %1: the window could not be encoded as PNG").arg(path);
    try {
        // atomic: a full disk leaves the old file (or none), never a partial PNG
        writeFileAtomically(std::filesystem::path(QFile::encodeName(path).toStdString()),
                            std::string_view(png.constData(), static_cast<std::size_t>(png.size())));
    } catch (const std::exception& e) {
        return QString::fromUtf8(e.what());
    }
    return {};
}

void HeadlessRun::capture(int exitCode) {
    if (done_) return;
    done_ = true;
    watchdog_.stop();
    const double wall = static_cast<double>(stopNs_ > 0 ? stopNs_ : wall_.nsecsElapsed()) * 1e-9;
    const double t = window_.controller().status().simTime;
    std::fprintf(stdout, "heavelab: t = %.3f s simulated in %.3f s wall (%.0fx real time)\n", t,
                 wall, wall > 0 ? t / wall : 0.0);
    if (!path_.isEmpty()) {
        window_.plotPanel()->refreshNow();
        const QPixmap shot = window_.grab();
        const QString err = writeScreenshot(shot, path_);
        if (!err.isEmpty()) {
            std::fprintf(stderr, "heavelab: %s\n", qPrintable(err));
            exitCode = 2;
        } else {
            std::fprintf(stdout, "heavelab: screenshot %s (%dx%d)\n", qPrintable(path_), shot.width(),
                         shot.height());
        }
    }
    if (!reportPath_.isEmpty()) {
        // the window's own report: its KPI runs on pool threads, this loop turning meanwhile
        ReportExport& report = window_.reportExport();
        connect(&report, &ReportExport::finished, this, [this, exitCode, &report](const QString&, bool ok, const QString& err) {
            if (!ok) {
                std::fprintf(stderr, "heavelab: %s\n", qPrintable(err));
                finish(2);
                return;
            }
            const RunReportTimings& rt = report.timings();
            std::fprintf(stdout,
                         "heavelab: report %s (%d pages, %lld bytes; content %.0f ms of which KPI runs %.0f ms, "
                         "PDF %.0f ms)\n",
                         qPrintable(reportPath_), rt.pages, static_cast<long long>(rt.bytes), rt.buildMs, rt.metricsMs,
                         rt.renderMs);
            finish(exitCode);
        });
        const QString err = report.start(reportPath_);
        if (err.isEmpty()) return;
        std::fprintf(stderr, "heavelab: %s\n", qPrintable(err));
        exitCode = 2;
    }
    finish(exitCode);
}

void HeadlessRun::finish(int exitCode) {
    std::fflush(stdout);
    emit finished(exitCode);
}

}  // namespace heavelab::ui
