#include "ui/views/report/report_export.h"

#include "ui/views/main_window.h"

namespace heavelab::ui {

ReportExport::ReportExport(MainWindow& window) : QObject(&window), window_(window) {
    connect(&job_, &ReportKpiJob::progress, this, &ReportExport::progress);
    connect(&job_, &ReportKpiJob::finished, this, &ReportExport::onKpisDone);
}

QString ReportExport::start(const QString& path, const ReportOptions& options) {
    if (job_.running()) return tr("report %1: a report is being prepared already").arg(path);
    const QString refused = reportTargetError(path, reportInputs(window_));
    if (!refused.isEmpty()) return refused;
    path_ = path;
    options_ = options;
    lanes_ = reportLanes(window_);
    job_.start(lanes_);
    return {};
}

void ReportExport::onKpisDone(bool completed) {
    if (!completed) {
        emit finished(path_, false, QStringLiteral("cancelled"));
        return;
    }
    RunReportTimings t;
    t.metricsMs = job_.elapsedMs();
    const QString err = writeRunReport(window_, path_, lanes_, job_.results(), options_, &t);
    if (err.isEmpty()) timings_ = t;
    emit finished(path_, err.isEmpty(), err);
}

}  // namespace heavelab::ui
