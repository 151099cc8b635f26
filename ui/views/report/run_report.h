// The one-click run report: File -> Report... and `heavelab ... --run-for S --report out.pdf`. Content, in order: title, date, HeaveLab version and git revision, the scenario and
// lanes; per lane the keys that differ from the parameter table's defaults; the four live charts
// over the whole recorded run (vector); per lane the KPI table; the frequency response (Bode, as
// the Frequency tab) and the modal table; the full parameter table.
//
// The KPI numbers are those `heavelab-cli run` prints for the same scenario: each lane's
// scenario is run again exactly as `run` does, off the UI thread (ui/session/report_kpi_job.h),
// and the values are formatted by model/analysis/metric_text.h, the CLI's JSON number format.
// So they do not depend on how far, how fast or with which live edits the window has run: the
// report says so. Lanes B and C are on lane A's sea (model/run/lanes.h) without events, as
// `heavelab-cli compare`.
// Thread: UI thread (the charts are painted from the window's views); no simulation runs here.
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "ui/session/report_kpi_job.h"
#include "ui/views/report/report_document.h"

namespace heavelab::ui {

class MainWindow;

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
                              const std::vector<LaneKpis>& kpis, RunReportTimings* timings = nullptr);
// Builds, renders and writes that report atomically; refuses to overwrite the scenario file.
// Returns an empty string or a one-line error naming the file.
QString writeRunReport(MainWindow& window, const QString& path, const std::vector<Scenario>& lanes,
                       const std::vector<LaneKpis>& kpis, RunReportTimings* timings = nullptr);
// The whole report in one call: the KPI runs on a ReportKpiJob while this thread's event loop
// keeps turning, then written as above.
QString writeRunReport(MainWindow& window, const QString& path, RunReportTimings* timings = nullptr);

// The report's text for a parameter value: choice names, true/false, "derived" for a derivable
// key left to the derivation from the other keys, else the shortest round-trip number (as the CLI).
QString paramValueText(const Params& p, const ParamSpec& spec);
QString paramDefaultText(const ParamSpec& spec);
// The keys of p that differ from the parameter table's defaults, in table order.
std::vector<const ParamSpec*> changedFromDefaults(const Params& p);

}  // namespace heavelab::ui
