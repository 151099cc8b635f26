// ConsoleSession: the driller's console of lane A in the live run — its feed (the model's
// instruments and scorer, console_feed.h), the scenario it scores against, and the session log:
// the trainee's events added this run, the trainee actions applied so far and lane A's continued
// live edits (what a saved session lists). A snapshot keeps a ConsoleState; backtrack restores it.
// The backtracks themselves outlive that restore: they are what the instructor did to the run.
// Thread: the worker's.
#pragma once

#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/io/scenario.h"
#include "model/run/events.h"
#include "model/training/console_actions.h"
#include "ui/session/console_feed.h"
#include "ui/session/session_file.h"

namespace heavelab::ui {

struct ConsoleLog {
    std::vector<ScenarioEvent> traineeEvents;  // added by console actions (this run)
    std::vector<SessionAction> actions;        // trainee actions applied (this run)
    std::vector<SessionEdit> edits;            // continued live edits of lane A (this run)
    bool operator==(const ConsoleLog&) const = default;
};

// The console at one moment: a copy of the feed (instruments' filters, scorer) and the log.
struct ConsoleState {
    std::unique_ptr<ConsoleFeed> feed;  // null: no console figures for that run
    ConsoleLog log;
};

struct Lane;

// A console action applied (at its event time t) or refused (one line why).
struct ActionResult {
    bool applied = false;
    double t = 0;
    QString refused;
};

class ConsoleSession {
public:
    static constexpr std::int64_t kReportPeriodNs = 100'000'000;  // the console at ~10 Hz

    // The scenario the scorer judges (its t_end and scoring section).
    void setScenario(const Scenario& scenario) { scenario_ = scenario; }
    const Scenario& scenario() const { return scenario_; }

    // A new feed for lane A's run: its parameters and its event schedule (a "fault" given as an
    // index refers to them). A bad scoring section leaves no feed: no console figures.
    void restart(const Params& paramsA, const std::vector<ScenarioEvent>& runEvents);
    void replayFirstSample();  // lane A's t = 0 sample into the new feed (a late restart)
    void clearLog() {
        log_ = {};
        backtracks_.clear();
    }

    void onSample(const Sample& s, long k);  // lane A's k-th sample of the run
    // A timed event the run applied at t (params from then on); trainee events join the actions.
    void onEventApplied(const ScenarioEvent& e, double t, const Params& params);

    // A trainee action on lane A (the rules of model/training/console_actions.h, on top of the
    // trainee's events not yet reached) as an event at the next quiet output time: it joins the
    // run's schedule and the recipe's schedule in force — added quietly, as if it had been
    // there all along — so the run is that of the scenario with the action written in.
    ActionResult applyAction(Lane& a, const ConsoleAction& action);
    void addEdit(SessionEdit e) { log_.edits.push_back(std::move(e)); }
    bool isTrainees(const ScenarioEvent& e) const;
    const ConsoleLog& log() const { return log_; }
    // The run went back to the snapshot at t from the time `from`. Backtracks to later times
    // than t are dropped: they were made in the future that is given up (as its snapshots are).
    void noteBacktrack(double t, double from);
    const std::vector<SessionBacktrack>& backtracks() const { return backtracks_; }

    bool due(std::int64_t nowNs) const { return nowNs - lastReportNs_ >= kReportPeriodNs; }
    // The report for the UI (none without a feed); the period starts again at nowNs.
    std::optional<ConsoleReport> report(std::uint64_t runId, bool final, std::int64_t nowNs);
    std::string scoreJson() const { return feed_ ? feed_->scoreJson() : std::string(); }

    ConsoleState capture() const;
    void restore(const ConsoleState& state);

private:
    std::unique_ptr<ConsoleFeed> feed_;
    Scenario scenario_;
    ConsoleLog log_;
    std::vector<SessionBacktrack> backtracks_;
    Sample firstSample_;  // lane A's t = 0 sample
    std::int64_t lastReportNs_ = 0;
};

}  // namespace heavelab::ui
