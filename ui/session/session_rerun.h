// The re-run of a saved session from its start, as the live run went: the model from the
// session's start parameters with every event of the run (the trainee's actions among them)
// from t = 0; at each snapshot the solver restarts from the state at that sample, as
// Simulation::snapshot() restarted it live; each backtrack to a snapshot is replayed as a restore
// of the state taken there (Simulation::restore), the continuation the record holds after it.
// The run's state is one struct (SimulationState) and a snapshot is a copy of it, so this
// reproduces the record of a session whose only edits are snapshots bit for bit
// (SessionData::exactRerun()); with other live edits it is the run without them. Qt-free.
// Thread: any.
#pragma once

#include "model/run/simulation.h"
#include "ui/session/session_file.h"

namespace heavelab::ui {

// Samples 0 .. s.rows-1 into sink. Throws SimulationError (solver failure) or
// std::invalid_argument (bad events; a backtrack to a time with no snapshot).
void rerunSession(const SessionData& s, SampleSink& sink);

// The re-run's samples as the record stores them (float64, signal-table order).
std::vector<double> rerunSessionRecord(const SessionData& s);

}  // namespace heavelab::ui
