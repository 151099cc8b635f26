// SimWorker's entry points for the exercise and lane A's driller's console: the timeline,
// "trigger now", snapshots and backtrack, console actions, the scored scenario and the session
// save (the worker's core is sim_worker.cpp).
#include <exception>

#include "ui/session/background_jobs.h"
#include "ui/session/edit_mailbox.h"
#include "ui/session/exercise_timeline.h"
#include "ui/session/messages.h"
#include "ui/session/sim_controller.h"
#include "ui/session/sim_worker.h"

namespace heavelab::ui {

void SimWorker::saveSession(const QString& path, const Scenario& meta, const SessionPeople& people) {
    if (!ready() || lanes_.a().samples < 2) {
        toUi(&SimController::deliverSessionSaved, path, false,
             QStringLiteral("nothing recorded yet: run the exercise first"));
        return;
    }
    startSessionSave(lanes_, console_, meta, people, path, [c = ui_](const QString& p, bool ok, const QString& m) {
        post(c, &SimController::deliverSessionSaved, p, ok, m);
    });
}

// ---- the driller's console

void SimWorker::restartConsole() {
    if (ready()) console_.restart(lanes_.a().params, lanes_.simA().eventSchedule().events());
}

void SimWorker::setConsoleScenario(const Scenario& scenario) {
    console_.setScenario(scenario);
    // an exercise ends at its t_end; a plain scenario runs on
    clock_.setEndTime(scenario.scoring ? scenario.params[P::t_end] : kNoStopTime);
    emitStatus();
    // otherwise from the next run (a scenario load restarts the run right after this)
    if (ready() && lanes_.simA().sampleIndex() <= 0) {
        restartConsole();
        if (lanes_.simA().sampleIndex() == 0) console_.replayFirstSample();
    }
}

void SimWorker::emitConsole(bool final) {
    if (!ready()) return;
    if (auto r = console_.report(runId_, final, wall_.nsecsElapsed())) {
        r->score.exerciseOver = ready() && clock_.atEnd(lanes_.simA().time(), lanes_.a().params[P::dt_out]);
        r->score.final = r->score.final || r->score.exerciseOver;
        toUi(&SimController::deliverConsoleReady, *r);
    }
}

void SimWorker::applyConsoleAction(const ConsoleAction& action) {
    drainEdits();  // edits posted before the action apply first
    if (!ready() || state_ == RunState::kFailed) return;
    const ActionResult r = console_.applyAction(lanes_.a(), action);
    if (!r.applied) {
        toUi(&SimController::deliverParamsRejected,
             paramsReport(0, EditEffect::kNone, {}, lanes_.a().params, r.refused, lanes_.simA().time()));
        return;
    }
    if (state_ != RunState::kRunning) {
        // paused: show the action at once (one sample step takes it to its time)
        advanceUntil(r.t, wall_.nsecsElapsed() + 200'000'000);
        flushBatch();
        emitStatus();
        emitConsole(false);
    }
}

// ---- the exercise: events, faults triggered now, snapshots

void SimWorker::onScheduledEvent(Lane& lane, const ScenarioEvent& e, double t) {
    toUi(&SimController::deliverParamsApplied, mirrorScheduledEvent(lane, e, t));
    flushSoon_ = true;
    if (lane.index != 0) return;
    configureKpi();  // a sea-state event changes the KPI period
    console_.onEventApplied(e, t, lane.params);
}

void SimWorker::setEvents(std::vector<ScenarioEvent> events) {
    if (!ready()) return;
    events = EventSchedule(std::move(events)).events();
    try {
        for (const auto& l : lanes_) validateEvents(l->base, events);
    } catch (const std::exception& e) {
        toUi(&SimController::deliverParamsRejected,
             paramsReport(0, EditEffect::kNone, {QStringLiteral("events")}, lanes_.a().params,
                          QStringLiteral("timeline not applied: %1").arg(shortMessage(e.what())), lanes_.simA().time(),
                          &lanes_.a().base));
        return;
    }
    events_ = std::move(events);
    lanes_.reschedule(events_);
}

void SimWorker::triggerNow(const ScenarioEvent& e) {
    if (!ready() || state_ == RunState::kFailed) return;
    const TriggerResult r = triggerOnLanes(lanes_, e, simTime());
    if (r.refused) {
        toUi(&SimController::deliverParamsRejected, *r.refused);
        return;
    }
    for (const ParamsReport& p : r.applied) toUi(&SimController::deliverParamsApplied, p);
    if (r.failure) {
        fail(r.failure->what, r.failure->t);
        return;
    }
    configureKpi();
    flushSoon_ = true;
    if (state_ != RunState::kRunning) flushBatch();
    emitStatus();
}

void SimWorker::takeSnapshot(const QString& name) {
    if (!ready() || state_ == RunState::kFailed) return;
    flushBatch();  // the record holds every sample up to now
    Snapshot snap;
    snap.info.id = snapshots_.takeId();
    snap.info.t = simTime();
    snap.info.name = name.isEmpty() ? QStringLiteral("t = %1 s").arg(snap.info.t, 0, 'f', 2) : name;
    snap.events = events_;
    if (auto f = captureLanes(lanes_, snap)) {
        fail(f->what, f->t);
        return;
    }
    snap.console = console_.capture();
    snapshots_.add(std::move(snap));
    emitSnapshots();
}

void SimWorker::backtrack(int snapshotId) {
    if (!ready()) return;
    const Snapshot* snap = snapshots_.find(snapshotId);
    if (snap == nullptr || snap->lanes.size() != lanes_.size()) return;
    flushBatch();  // the old run's last extents go out under the old run id
    mailbox_->take();  // edits aimed at the future that is discarded
    const double from = simTime();
    ++runId_;
    restoreLanes(lanes_, *snap, runId_, events_);
    console_.restore(snap->console);  // the console (instruments' filter, scorer) and the log as then
    console_.noteBacktrack(snap->info.t, from);  // the session lists it
    snapshots_.backtrackTo(snapshotId);
    if (state_ == RunState::kFailed) state_ = RunState::kPaused;
    clock_.rearm(lanes_.simA().time(), wall_.nsecsElapsed());
    configureKpi();
    flushBatch();
    reportAll();
    emitSnapshots();
    emitStatus();
    emitKpi();
}

void SimWorker::emitSnapshots() { toUi(&SimController::deliverSnapshots, snapshots_.infos()); }

}  // namespace heavelab::ui
