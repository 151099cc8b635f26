// CSV export and session save on a pool thread; the session's header (background_jobs.h).
#include "ui/session/background_jobs.h"

#include <QFile>
#include <QThreadPool>

#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>

#include "model/physics/signal_table.h"
#include "ui/session/messages.h"

namespace heavelab::ui {

void startCsvExport(const LaneSet& lanes, QString path, std::shared_ptr<std::atomic<bool>> cancel, JobProgress progress,
                    JobDone done) {
    std::vector<LaneRecipe> recipes;
    for (const auto& l : lanes) recipes.push_back({lanes.size() > 1 ? laneName(l->index) : QString(), l->recipe});
    const long rows = lanes.simA().sampleIndex() + 1;
    QThreadPool::globalInstance()->start([recipes = std::move(recipes), rows, path = std::move(path),
                                          cancel = std::move(cancel), progress = std::move(progress),
                                          done = std::move(done)] {
        const QString err = writeLanesCsv(recipes, rows, path, progress, *cancel);
        done(path, err.isEmpty(), err);
    });
}

SessionData assembleSession(const Scenario& meta, const std::optional<ScoringConfig>& scoring, const RunRecipe& recipe,
                            double dt, long rows, const ConsoleLog& log, std::string scoreJson,
                            const std::vector<SessionBacktrack>& backtracks) {
    const double tLast = static_cast<double>(rows - 1) * dt;
    SessionData data;
    data.scenario = meta;
    data.scenario.scoring = scoring;
    data.scenario.params = recipe.initial;
    data.scenario.params.setRaw(P::t_end, tLast);
    data.scenario.events.clear();
    for (const ScenarioEvent& e : recipe.events) {
        if (e.t > tLast) continue;  // not reached: not part of this session
        data.scenario.events.push_back(e);
        const bool mine = std::find(log.traineeEvents.begin(), log.traineeEvents.end(), e) != log.traineeEvents.end();
        data.eventSources.push_back(mine || e.by == EventSource::kTrainee ? "trainee" : "scenario");
    }
    data.actions = log.actions;
    // Anything applied between samples rather than as an event is listed: a snapshot (the re-run
    // restarts the solver there too, exactly), a re-scheduled timeline, a fault triggered now or
    // a parameter edit (these make the re-run close, not exact); the log names each.
    std::vector<bool> used(log.edits.size(), false);
    for (const RecipeEdit& re : recipe.edits) {
        SessionEdit se{static_cast<double>(re.k) * dt, {}};
        for (std::size_t i = 0; i < log.edits.size() && se.keys.empty(); ++i)
            if (!used[i] && std::abs(log.edits[i].t - se.t) < 0.5 * dt && !re.reschedule && !re.snapshot) {
                used[i] = true;
                se.keys = log.edits[i].keys;
            }
        if (se.keys.empty())
            se.keys = {std::string(re.reschedule ? kSessionEditReschedule
                                   : re.snapshot  ? kSessionEditSnapshot
                                                  : kSessionEditTriggerNow)};
        data.edits.push_back(std::move(se));
    }
    for (const SessionBacktrack& b : backtracks)
        if (b.t <= tLast) data.backtracks.push_back(b);
    data.scoreJson = std::move(scoreJson);
    data.dt = dt;
    data.rows = rows;
    return data;
}

void startSessionSave(const LaneSet& lanes, const ConsoleSession& console, const Scenario& meta,
                      const SessionPeople& people, QString path, JobDone done) {
    const Lane& a = lanes.a();
    auto data = std::make_shared<SessionData>(assembleSession(meta, console.scenario().scoring, a.recipe,
                                                              a.params[P::dt_out], a.samples, console.log(),
                                                              console.scoreJson(), console.backtracks()));
    data->trainee = people.trainee;
    data->instructor = people.instructor;
    RunRecipe recipe = a.recipe;
    QThreadPool::globalInstance()->start([data = std::move(data), recipe = std::move(recipe), path = std::move(path),
                                          done = std::move(done)] {
        struct Rows : SampleSink {
            std::vector<double>& out;
            explicit Rows(std::vector<double>& o) : out(o) {}
            void onSample(const Sample& s) override {
                for (const SignalSpec& sp : signalTable()) out.push_back(sp.read(s));
            }
        } sink(data->samples);
        const long rows = data->rows;
        data->samples.reserve(static_cast<std::size_t>(rows) * kSignalCount);
        const std::atomic<bool> never{false};
        QString err = replayRecipe(recipe, rows, sink, never);
        if (err.isEmpty() && data->samples.size() != static_cast<std::size_t>(rows) * kSignalCount)
            err = QStringLiteral("the run could not be recomputed to its last sample");
        if (err.isEmpty()) {
            try {
                saveSessionFile(*data, std::filesystem::path(QFile::encodeName(path).toStdString()));
            } catch (const std::exception& e) {
                err = shortMessage(e.what());
            }
        }
        done(path, err.isEmpty(), err);
    });
}

}  // namespace heavelab::ui
