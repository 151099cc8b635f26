// Lane A's driller's console in the live run: feed, scored scenario and session log
// (console_session.h).
#include "ui/session/console_session.h"

#include <algorithm>
#include <exception>

#include "ui/session/lane_set.h"
#include "ui/session/messages.h"

namespace heavelab::ui {

void ConsoleSession::restart(const Params& paramsA, const std::vector<ScenarioEvent>& runEvents) {
    Scenario sc = scenario_;
    sc.params = paramsA;  // what lane A runs with; the scenario's t_end (the scorer's window)
    // the feed hears of each event when the run applies it
    sc.events = runEvents;
    try {
        feed_ = std::make_unique<ConsoleFeed>(sc);
    } catch (const std::exception&) {
        feed_.reset();  // a bad scoring section: no console figures for this run
    }
    lastReportNs_ = 0;
}

void ConsoleSession::replayFirstSample() {
    if (feed_) feed_->onSample(firstSample_);
}

void ConsoleSession::onSample(const Sample& s, long k) {
    if (k == 0) firstSample_ = s;
    if (feed_) feed_->onSample(s);
}

bool ConsoleSession::isTrainees(const ScenarioEvent& e) const {
    return std::find(log_.traineeEvents.begin(), log_.traineeEvents.end(), e) != log_.traineeEvents.end();
}

void ConsoleSession::onEventApplied(const ScenarioEvent& e, double t, const Params& params) {
    if (feed_) feed_->onEvent(e, t, params);
    if (isTrainees(e))
        for (const auto& [id, v] : e.set) log_.actions.push_back({t, std::string(paramSpec(id).key), v, e.label});
}

ActionResult ConsoleSession::applyAction(Lane& a, const ConsoleAction& action) {
    Simulation& sim = *a.sim;
    const Params now = pendingParams(a.params, log_.traineeEvents, sim.time());
    ScenarioEvent e;
    try {
        e = consoleActionEvent(now, action, sim.nextQuietEventTime());
        requireContinuesRun(now, e);
        sim.addEvent(e);
    } catch (const std::exception& ex) {
        const QString label = QString::fromStdString(e.label);
        return {false, 0, QStringLiteral("%1 refused: %2").arg(label, shortMessage(ex.what()))};
    }
    log_.traineeEvents.push_back(e);
    RecipeEdit* last = nullptr;  // the last re-schedule's, else the start schedule
    for (RecipeEdit& re : a.recipe.edits)
        if (re.reschedule) last = &re;
    (last != nullptr ? last->events : a.recipe.events) = sim.eventSchedule().events();
    return {true, e.t, {}};
}

std::optional<ConsoleReport> ConsoleSession::report(std::uint64_t runId, bool final, std::int64_t nowNs) {
    lastReportNs_ = nowNs;
    if (!feed_) return std::nullopt;
    return feed_->report(runId, final);
}

ConsoleState ConsoleSession::capture() const { return {feed_ ? feed_->clone() : nullptr, log_}; }

void ConsoleSession::noteBacktrack(double t, double from) {
    std::erase_if(backtracks_, [&](const SessionBacktrack& b) { return b.t > t; });
    backtracks_.push_back({t, from});
}

void ConsoleSession::restore(const ConsoleState& state) {
    feed_ = state.feed ? state.feed->clone() : nullptr;
    log_ = state.log;
}

}  // namespace heavelab::ui
