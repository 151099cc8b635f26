// ConsoleFeed: the one place that turns samples into what the driller's console shows — the
// model's rig instruments (model/rig_instruments.h: hook load, the WOB indicator as a rig
// computes it, stroke bands, alarms) and the model's scorer (model/scoring.h), both fed sample by
// sample and told of every timed event. The worker runs one for lane A while live; a replay runs
// one over the session's record; so live and replay show the same numbers for the same samples.
// Qt Core only (the report's strings); not thread-safe (one owner).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/run/events.h"
#include "model/physics/params.h"
#include "model/training/rig_instruments.h"
#include "model/io/scenario.h"
#include "model/physics/signals.h"
#include "ui/session/console_types.h"

namespace heavelab::ui {

class ConsoleFeed {
public:
    // scenario: the run's start parameters (with the scenario's t_end: the scorer's window) and
    // its scoring section; the events come one by one through onEvent as the run applies them.
    explicit ConsoleFeed(const Scenario& scenario);
    ~ConsoleFeed();
    ConsoleFeed(const ConsoleFeed&) = delete;
    ConsoleFeed& operator=(const ConsoleFeed&) = delete;

    void onSample(const Sample& s);
    // A timed event applied at t; params = the parameters from then on.
    void onEvent(const ScenarioEvent& e, double t, const Params& params);

    ConsoleReading reading() const;
    ConsoleSetup setup() const;
    // Alarm bits active at any sample since the last call.
    unsigned takeRaised();
    ScoreSnapshot score(bool final) const;
    // The score as `heavelab-cli run --score` prints it ("" if there is no scorer).
    std::string scoreJson() const;
    long samples() const { return samples_; }
    ScoreReport scoreReport() const;
    InstrumentReading instruments() const;  // the model's last reading, unconverted

    std::unique_ptr<ConsoleFeed> clone() const;  // for snapshots / backtrack

    // A full report (takes the raised bits).
    ConsoleReport report(std::uint64_t runId, bool final);

private:
    ConsoleFeed() = default;
    struct Impl;
    std::unique_ptr<Impl> d_;
    long samples_ = 0;
};

// A Sample rebuilt from one row of signal-table values (a session's record): t, the signals, and
// the states the table holds (x1, x5, x7, x9, x11, x13, x15). Enough for the instruments and the
// scorer, which read signals only.
Sample sampleFromRow(double t, const double* row);

}  // namespace heavelab::ui
