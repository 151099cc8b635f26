// ReportExport: File -> Report... without the window waiting. start() takes the lanes'
// scenarios as they are now and hands their KPI runs to a ReportKpiJob (pool threads, progress,
// cancel); when they are done the report is built, rendered and written on the UI thread
// (charts and the frequency response are painted from widgets) and finished() says how it went.
// Thread: UI thread only.
#pragma once

#include <QObject>
#include <QString>

#include <vector>

#include "model/io/scenario.h"
#include "ui/session/report_kpi_job.h"
#include "ui/views/report/run_report.h"

namespace heavelab::ui {

class MainWindow;

class ReportExport : public QObject {
    Q_OBJECT
  public:
    explicit ReportExport(MainWindow& window);

    // Starts a report to path: an empty string, or why not (no name, the scenario file, a
    // report already being prepared).
    QString start(const QString& path, const ReportOptions& options = {});
    void cancel() { job_.cancel(); }
    bool running() const { return job_.running(); }
    // Of the last report started (its notes prefill the next one's).
    const ReportOptions& lastOptions() const { return options_; }
    // Of the last report written.
    const RunReportTimings& timings() const { return timings_; }

  signals:
    void progress(double fraction);  // the KPI runs' share done, 0..1
    // message: the one-line error, "cancelled", or empty when written
    void finished(const QString& path, bool ok, const QString& message);

  private:
    void onKpisDone(bool completed);

    MainWindow& window_;
    ReportKpiJob job_;
    QString path_;
    ReportOptions options_;
    std::vector<Scenario> lanes_;
    RunReportTimings timings_;
};

}  // namespace heavelab::ui
