// The run report: File -> Report... and `heavelab ... --run-for S --report out.pdf`. Content, in
// order: title, date, HeaveLab version and git revision, the scenario and lanes (a lane whose
// parameters differ from the scenario it was loaded from is called modified); the notes; per
// lane the keys that differ from the parameter table's defaults; the four live charts over the
// chosen time range (default: the metric window; vector); one KPI table with every lane side by
// side and B - A, C - A; the sweep and operability results when they were run; the frequency
// response (Bode, as the Frequency tab) and the modal table; the full parameter table.
//
// The KPIs are those `heavelab-cli run` computes for the same scenario: each lane's scenario is
// run again exactly as `run` does, off the UI thread (ui/session/report_kpi_job.h), so they do
// not depend on how far, how fast or with which live edits the window has run. They are shown
// with the KPI dock's names and units at 4 significant digits (report_sections.h), parameter
// values at 6. Lanes B and C are on lane A's sea (model/run/lanes.h) without events, as
// `heavelab-cli compare`.
// Thread: UI thread (the charts are painted from the window's views); no simulation runs here.
#pragma once

#include <QString>
#include <QStringList>

#include <limits>
#include <utility>
#include <vector>

#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "ui/session/report_kpi_job.h"
#include "ui/views/report/report_document.h"

namespace heavelab::ui {

class MainWindow;

// What the user chooses for a report.
struct ReportOptions {
    // The charts' time range [s]; NaN = the metric window [t_win0, t_end), within what was recorded.
    double chartFrom = std::numeric_limits<double>::quiet_NaN();
    double chartTo = std::numeric_limits<double>::quiet_NaN();
    QString notes;  // free text, paragraphs separated by blank lines; none when empty
};

struct RunReportTimings {
    double metricsMs = 0;  // the lanes' model runs (the KPI job, wall time)
    double buildMs = 0;    // the whole content model, the KPI runs included
    double renderMs = 0;   // PDF rendering and writing
    int pages = 0;
    qint64 bytes = 0;
};

// The report's lanes: lane A's scenario (its events included) and lanes B, C on its sea.
std::vector<Scenario> reportLanes(const MainWindow& window);
// The files the report must never overwrite (every lane's scenario file).
QStringList reportInputs(MainWindow& window);

// The content model of the window's report: lanes as reportLanes() gave them, their KPIs
// (one entry per lane, from the ReportKpiJob), charts of the window's run stores.
ReportDocument buildRunReport(MainWindow& window, const std::vector<Scenario>& lanes,
                              const std::vector<LaneKpis>& kpis, const ReportOptions& options = {},
                              RunReportTimings* timings = nullptr);
// The charts' time range of options for the window's recorded run: the range chosen, else the
// metric window, each clipped to what was recorded (the whole record when that leaves nothing).
std::pair<double, double> reportChartRange(MainWindow& window, const Scenario& laneA,
                                           const ReportOptions& options);
// Builds, renders and writes that report atomically; refuses to overwrite the scenario file.
// Returns an empty string or a one-line error naming the file.
QString writeRunReport(MainWindow& window, const QString& path, const std::vector<Scenario>& lanes,
                       const std::vector<LaneKpis>& kpis, const ReportOptions& options = {},
                       RunReportTimings* timings = nullptr);
// The whole report in one call: the KPI runs on a ReportKpiJob while this thread's event loop
// keeps turning, then written as above.
QString writeRunReport(MainWindow& window, const QString& path, RunReportTimings* timings = nullptr,
                       const ReportOptions& options = {});

// The report's text of a parameter's default ("derived" for a derivable key).
QString paramDefaultText(const ParamSpec& spec);
// The keys of p whose report text differs from the default's, in table order (a derivable key
// is changed when given).
std::vector<const ParamSpec*> changedFromDefaults(const Params& p);
// "A3", or "A3 (modified)" when the lane's parameters (or lane A's events) differ from the
// scenario it was loaded from, compared as the report prints them.
QString reportLaneTitle(MainWindow& window, const std::vector<Scenario>& lanes, int lane);

}  // namespace heavelab::ui
