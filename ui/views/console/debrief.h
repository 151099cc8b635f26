// The debrief PDF of a training session: File -> Debrief... and
// `heavelab --session FILE --debrief out.pdf`. Content: the exercise (scenario, length, whether
// the record re-runs exactly), the score 0-100 with its breakdown (the model's scorer over the
// whole record), the event timeline (every event of the run — scenario, instructor, trainee —
// and the trainee's actions and live edits, in time order), then per group of events close in
// time the charts around it (+-30 s: bit load with the WOB indicator's inputs, rope and hook
// load, stroke) with the events marked; bounded in size however many events (debrief_bounds.h). Written with the report writer of ui/views/report/ (ReportDocument, vector charts,
// atomic write). Thread: UI thread.
#pragma once

#include <QString>
#include <QStringList>

namespace heavelab::ui {

class ReportDocument;
class SessionReplay;

inline constexpr double kDebriefWindow = 30.0;  // s either side of an event

// "" on success, else one line naming the file and the cause. inputs: files the PDF must not
// overwrite (the session file).
QString writeDebriefPdf(const SessionReplay& replay, const QString& path, const QStringList& inputs = {});
// The debrief's text as it appears in the PDF (for tests; empty without the report writer).
QString debriefPlainText(const SessionReplay& replay);

}  // namespace heavelab::ui
