// The run report's sections that compare and summarise: the number format of every value in the
// report, the side-by-side KPI table (each lane, B - A and C - A, absolute and %), which keys a
// lane changed, the sweep and operability results when they were run, and the notes block.
// KPI names and units come from the window's KPI table (ui/views/kpi_catalog.h).
// Thread: UI thread (the study views are read).
#pragma once

#include <QString>

#include <vector>

#include "model/io/scenario.h"
#include "ui/session/report_kpi_job.h"
#include "ui/views/report/report_document.h"

namespace heavelab::ui {

class OperabilityView;
class SweepView;

// The report's text for a number: 4 significant digits (significantText).
QString reportNumber(double v);
// A parameter value as the report shows it: choice names, true/false, "derived" for a derivable
// key left to the derivation, else at most 6 significant digits.
QString reportParamText(const Params& p, const ParamSpec& spec);
// The keys whose report text differs between p and reference, in table order (so a value that
// prints as its reference, 1.2000000000000002 against 1.2, is not a change).
std::vector<const ParamSpec*> changedKeys(const Params& p, const Params& reference);

// One table: a row per KPI (name and unit as in the window), a column per lane, then B - A and
// C - A (absolute, and % of |A|).
void addKpiComparison(ReportDocument& doc, const std::vector<Scenario>& lanes, const std::vector<LaneKpis>& kpis,
                      const std::vector<QString>& laneLabels);
// The study sections report results of the lanes as they are now (`lanes`, the report's
// scenarios): a study run on other parameters or events (an earlier scenario, or the lane before
// an edit) is left out, and a paragraph names the scenario it was run on and why it is not shown.
// The sweep's picture and its cases' KPI; nothing when no sweep case has run.
void addSweepSection(ReportDocument& doc, SweepView* sweep, const std::vector<Scenario>& lanes);
// Each lane's operability grid (pass/fail and the worst KPI per cell); nothing when none ran.
void addOperabilitySection(ReportDocument& doc, const OperabilityView* operability, const std::vector<Scenario>& lanes);
// The user's notes, paragraph by paragraph; nothing when empty.
void addNotes(ReportDocument& doc, const QString& notes);

}  // namespace heavelab::ui
