// The worker's jobs on a QThreadPool thread: the CSV export and the session save both replay
// a copy of the run recipe there (a Simulation of their own), so the live run goes on. The job
// touches nothing of the worker: it gets values, and reports through the callbacks (which
// queue calls to the UI thread). assembleSession builds, on the worker thread, the part of a
// session file that is not the record.
#pragma once

#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/io/scenario.h"
#include "ui/session/console_session.h"
#include "ui/session/lane_set.h"
#include "ui/session/run_recipe.h"
#include "ui/session/session_file.h"

namespace heavelab::ui {

using JobProgress = std::function<void(long done, long total)>;
// ok = message is empty
using JobDone = std::function<void(const QString& path, bool ok, const QString& message)>;

// The lanes' runs so far into path: one lane = heavelab-cli's CSV, several = a leading "lane"
// column (writeLanesCsv). cancel is polled while it runs.
void startCsvExport(const LaneSet& lanes, QString path, std::shared_ptr<std::atomic<bool>> cancel, JobProgress progress,
                    JobDone done);

// The session of lane A's run of rows samples: meta's id, title and description; the scorer's
// scoring section; the recipe's start parameters with t_end at the last sample; the events
// reached (who made each); the trainee actions; and every change applied between samples — the
// parameter panel's edits by their keys, a "trigger now", a timeline re-schedule, a snapshot;
// and the backtracks to a snapshot reached. The samples are left to the job (saveSessionJob).
SessionData assembleSession(const Scenario& meta, const std::optional<ScoringConfig>& scoring,
                            const RunRecipe& recipe, double dt, long rows, const ConsoleLog& log,
                            std::string scoreJson, const std::vector<SessionBacktrack>& backtracks = {});

// Lane A's run as a session file: the header assembled now, the record recomputed from the
// recipe on the pool thread (float64, bit for bit the live run).
void startSessionSave(const LaneSet& lanes, const ConsoleSession& console, const Scenario& meta,
                      const SessionPeople& people, QString path,
                      JobDone done);

}  // namespace heavelab::ui
