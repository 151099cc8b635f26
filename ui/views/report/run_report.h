// The one-click run report (issue 9): File -> Report... and `heavelab ... --run-for S --report
// out.pdf`. Content, in order: title, date, HeaveLab version and git revision, the scenario and
// lanes; per lane the keys that differ from the parameter table's defaults; the four live charts
// over the whole recorded run (vector); per lane the spec 12.3 KPI table; the frequency response
// (Bode, as the Frequency tab) and the modal table (spec 14); the full parameter table.
//
// The KPI numbers are those `heavelab-cli run` prints for the same scenario: each lane's
// scenario is run again in-process exactly as `run` does (Simulation + its events +
// MetricsRecorder, advanced in the same 2-s chunks to t_end, metric window of spec 12.2) and the
// values are formatted by model/metric_text.h, the CLI's JSON number format. So they do not
// depend on how far, how fast or with which live edits the window has run: the report says so.
// Lanes B and C are on lane A's sea (model/lanes.h) without events, as `heavelab-cli compare`.
// Thread: UI thread (the lanes' KPI runs go to one std::async thread each, joined before it returns).
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "ui/views/report/report_document.h"

namespace heavelab::ui {

class MainWindow;

// Spec 12.3 metrics of sc as `heavelab-cli run` computes them. Throws std::exception (bad
// events, solver failure).
MetricList runScenarioMetrics(const Scenario& sc);

struct RunReportTimings {
    double metricsMs = 0;  // the lanes' model runs
    double buildMs = 0;    // the whole content model, metrics included
    double renderMs = 0;   // PDF rendering and writing
    int pages = 0;
    qint64 bytes = 0;
};

// The content model of the window's report (lanes, charts of its run stores).
ReportDocument buildRunReport(MainWindow& window, RunReportTimings* timings = nullptr);
// Builds, renders and writes the report atomically; refuses to overwrite the scenario file.
// Returns an empty string or a one-line error naming the file.
QString writeRunReport(MainWindow& window, const QString& path, RunReportTimings* timings = nullptr);

// The report's text for a parameter value: choice names, true/false, "derived" for a derivable
// key left to the spec 8/9 computation, else the shortest round-trip number (as the CLI).
QString paramValueText(const Params& p, const ParamSpec& spec);
QString paramDefaultText(const ParamSpec& spec);
// The keys of p that differ from the parameter table's defaults, in table order.
std::vector<const ParamSpec*> changedFromDefaults(const Params& p);

}  // namespace heavelab::ui
