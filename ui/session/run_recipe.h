// RunRecipe: how to recompute the current run exactly — the parameters it started from and the
// continued edits with the sample index at which each was applied. The model is deterministic
// and its output does not depend on where advanceTo() chunks end (tests/model), so replaying
// the recipe reproduces every sample bit for bit; the CSV export uses it, which keeps the
// export byte-identical to `heavelab-cli run --csv` without storing doubles while running.
// Edits that restart the run (re-balancing) start a new recipe. Timed events (an exercise, schema
// v2) are part of the recipe: the schedule the run started with, and every re-schedule (an
// instructor's timeline edit while running) at the sample where it was made, so the replay
// stops CVODE at the same event times and re-initialises it at the same instants.
// Thread: value type; built by the SimWorker, replayed on a pool thread.
#pragma once

#include <QString>

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include "model/run/events.h"
#include "model/physics/params.h"
#include "model/physics/signals.h"

namespace heavelab::ui {

struct RecipeEdit {
    long k = 0;       // applied right after sample k
    Params params;    // the whole parameter set from then on
    // a new event schedule set right after the parameters (Simulation::setEventSchedule)
    bool reschedule = false;
    std::vector<ScenarioEvent> events{};
    // a snapshot was taken here: Simulation::snapshot() re-initialises CVODE, so the replay does too
    bool snapshot = false;
};

struct RunRecipe {
    Params initial;   // as the worker runs it (open-ended t_end)
    std::vector<RecipeEdit> edits;
    std::vector<ScenarioEvent> events{};  // the schedule the run started with
};

struct LaneRecipe {
    QString label;    // the lane column's value ("A"); empty for a single run (no lane column)
    RunRecipe recipe;
};

// Several lanes in one file: header "lane," + the CLI's, then each lane's rows prefixed with its
// label, lane after lane. One lane with an empty label: exactly writeRecipeCsv().
QString writeLanesCsv(const std::vector<LaneRecipe>& lanes, long rows, const QString& path,
                      const std::function<void(long, long)>& progress,
                      const std::atomic<bool>& cancel);

// Recomputes samples 0 .. rows-1 of the recipe and writes them as heavelab-cli CSV to path
// (atomically). progress(done, total) is called now and then; cancel aborts (nothing written).
// Returns an empty string on success, else a one-line message.
QString writeRecipeCsv(const RunRecipe& recipe, long rows, const QString& path,
                       const std::function<void(long, long)>& progress,
                       const std::atomic<bool>& cancel);

// Recomputes samples 0 .. rows-1 of the recipe into sink (with the events applied on the way);
// cancel aborts. Returns an empty string on success, else a one-line message.
QString replayRecipe(const RunRecipe& recipe, long rows, SampleSink& sink, const std::atomic<bool>& cancel);

}  // namespace heavelab::ui
