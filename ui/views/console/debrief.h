// The debrief PDF of a training session: File -> Debrief... and
// `heavelab --session FILE --debrief out.pdf`. Content: the exercise (scenario, trainee and
// instructor, length, whether
// the record re-runs exactly), the score 0-100 with its breakdown (the model's scorer over the
// whole record), the event timeline (every event of the run — scenario, instructor, trainee —
// and the trainee's actions, live edits, snapshots and backtracks, in time order), then per group of events close in
// time the charts around it (+-30 s: bit load with the WOB indicator's inputs, rope and hook
// load, stroke) with the events marked; bounded in size however many events (debrief_bounds.h). Written with the report writer of ui/views/report/ (ReportDocument, vector charts,
// atomic write). Thread: UI thread.
#pragma once

#include <QString>
#include <QStringList>

#include "ui/views/report/report_charts.h"

namespace heavelab::ui {

class ReportDocument;
class RunStore;
class SessionReplay;

inline constexpr double kDebriefWindow = 30.0;  // s either side of an event

// The load chart around an event: bit load on the left axis, hook load on the right, each on its
// own scale (the bit load swings by kN where the hook load sits near a thousand) and titled by
// its signal.
TimeChartSpec debriefLoadChart(const RunStore& store, double t0, double t1, const ReportChartOptions& options = {});

// "" on success, else one line naming the file and the cause. inputs: files the PDF must not
// overwrite (the session file).
QString writeDebriefPdf(const SessionReplay& replay, const QString& path, const QStringList& inputs = {});
// The debrief's text as it appears in the PDF (for tests; empty without the report writer).
QString debriefPlainText(const SessionReplay& replay);

}  // namespace heavelab::ui
