// ScenarioSession: where each lane's scenario came from. Lane A is the ScenarioDocument (preset
// or file, its base parameters, its timeline, modified or not); lanes B and C keep the scenario
// (and file) they were loaded from, while the SimController says what they run now. load() is
// the one way a scenario reaches the run — open, preset, exercise, a comparison lane, a sweep
// case — so the document, the worker and the views learn of it in one order: the document
// changes, the worker gets the scenario, then loaded() tells the views. A lane the worker
// refuses to add (its parameters do not balance) loses its entry again.
// Thread: UI thread only. Qt Core only.
#pragma once

#include <QObject>
#include <QString>
#include <QStringList>

#include <array>

#include "model/io/scenario.h"
#include "ui/session/scenario_document.h"
#include "ui/session/session_types.h"

namespace heavelab::ui {

class SimController;

class ScenarioSession : public QObject {
    Q_OBJECT
  public:
    // initial: lane A's document as the controller was created with (nothing is loaded).
    ScenarioSession(SimController& controller, const ScenarioDocument& initial,
                    QObject* parent = nullptr);

    // A preset id or a readable scenario file (the model's reader: the CLI's limits and
    // messages); a file's scenario without an id takes the file's name. Throws std::exception.
    static Scenario resolve(const QString& presetOrFile);

    // Lane 0: s replaces lane A's document (file: where it came from, empty for a preset or an
    // exercise) and the run, its events included. Any other lane: a new lane (nextLane())
    // running s's parameters on lane A's sea, without events. Every lane restarts at t = 0. Returns
    // an empty string, or why the scenario was not loaded.
    QString load(int lane, const Scenario& s, const QString& file = QString());
    void removeLane(int lane);
    // The index a new lane gets, and why no lane can be added now (all lanes in use or asked
    // for) or an empty string.
    int nextLane() const { return count_; }
    QString whyNoNewLane() const;

    ScenarioDocument& document() { return lanes_[0]; }
    const ScenarioDocument& document() const { return lanes_[0]; }
    // What lane `lane` runs: lane A the document's scenario (its events included) with the
    // applied parameters; lanes B, C their source scenario with theirs, without events.
    Scenario laneScenario(int lane) const;
    // The scenario lane `lane` was loaded from, as loaded (lane A: the document's base).
    const Scenario& laneSource(int lane) const { return lanes_[static_cast<std::size_t>(lane)].base(); }
    // Saves lane B or C as a scenario of its own (a new identity when it differs from its
    // source); returns an empty string or a one-line error.
    QString saveLane(int lane, const QString& path) const;
    // "A: A3", "B: I1", ...: the lanes' letters and the ids they came from.
    QStringList laneTitles() const;
    // The scenario files the lanes came from (presets and exercises have none): an output must
    // not replace any of them.
    QStringList laneFiles() const;

  signals:
    void loaded(int lane);

  private:
    int running() const;  // the lanes the worker runs (its last status)

    SimController& controller_;
    std::array<ScenarioDocument, kMaxLanes> lanes_;
    // Lanes with a scenario here: ahead of the worker's count while an added lane is on its way
    // (two --compare lanes are asked for before the first status), so each gets its own entry.
    int count_ = 1;
};

}  // namespace heavelab::ui
