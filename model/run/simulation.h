// Simulation: one run of the drill-string and heave-compensator model, integrated by SUNDIALS
// CVODE (BDF, Newton, dense linear solver, analytic Jacobian), with CVODE root functions
// locating bit lift-off and touch-down.
//
// Threading: a Simulation is not thread-safe and owns its SUNDIALS context. Create, use and
// destroy it on one thread (the GUI's worker thread, or the CLI's). Params, Scenario, Sample and
// SolverStats are value types and may be copied across threads.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>

#include "model/physics/model_setup.h"
#include "model/physics/params.h"
#include "model/physics/signals.h"
#include "model/run/events.h"
#include "model/run/simulation_state.h"

namespace heavelab {

// A solver failure or a non-finite state: says what failed and at what simulated time.
class SimulationError : public std::runtime_error {
public:
    SimulationError(const std::string& what, double t) : std::runtime_error(what), t_(t) {}
    double time() const { return t_; }
private:
    double t_;
};

struct SolverStats {
    long steps = 0;         // CVODE internal steps
    long rhsEvals = 0;      // RHS evaluations (excluding Jacobian)
    long jacEvals = 0;      // analytic Jacobian evaluations
    long linSetups = 0;     // Newton matrix factorisations
    long errTestFails = 0;
    long nonlinConvFails = 0;
    long roots = 0;         // root-function returns
    long liftOffs = 0;      // contact -> no contact
    long touchDowns = 0;    // no contact -> contact
    long reinits = 0;       // CVodeReInit calls (roots, parameter edits)
};

enum class EditEffect {
    kNone,        // nothing changed
    kContinued,   // integration continues from the current state with the new constants
    kRestarted    // static balance changed (depths, bit weight, masses, sub...): restarted at t = 0
};

// A snapshot is the run state (simulation_state.h), copied: Simulation::snapshot() returns a copy of
// its SimulationState and restore() assigns one back, into this or any other Simulation.
using SimulationSnapshot = SimulationState;

class Simulation {
public:
    // Validates the parameters and balances the string statically; throws std::invalid_argument /
    // BalanceError with a message naming the key and the allowed range or the failed condition.
    explicit Simulation(const Params& params);
    ~Simulation();
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;

    // Back to t = 0 at the balanced equilibrium, with new or current parameters.
    void reset(const Params& params);
    void reset();

    // Integrate up to time tEnd (s), handing every output sample t_k = k*dt_out <= tEnd (and
    // contact events) to sink in time order. The sample at t = 0 is emitted by the first call.
    // Throws SimulationError on solver failure or a non-finite state; the Simulation then stays
    // at the last good sample and must be reset before advancing again.
    void advanceTo(double tEnd, SampleSink& sink);

    // Apply a parameter edit between advances (depth, bit-weight and other edits that
    // move the static balance restart from the new equilibrium at t = 0; others re-initialise
    // CVODE at the current time and continue). Throws std::invalid_argument on bad values,
    // leaving the run unchanged.
    EditEffect setParams(const Params& params);

    // Timed events (events.h) that advanceTo applies at exactly their times: CVODE stops there
    // (stop time), the event's keys are applied as a continued live edit at that instant, the
    // sink's onScheduledEvent is told, and integration goes on to the next output sample. Events
    // at or before time() are taken as past (except t = 0 before the first sample). reset()
    // rewinds the schedule; a restarting setParams edit rewinds it too (the run starts again at
    // t = 0 with the edited parameters, and the events apply again from there). An event that
    // would move the static balance fails the run with SimulationError (validateEvents refuses
    // such schedules up front). Setting a schedule mid-run re-initialises CVODE at time().
    void setEventSchedule(EventSchedule schedule);
    const EventSchedule& eventSchedule() const;

    // Live actions as exact events (a trainee's console action must score as the same
    // action written as an event in the file). CVODE may already have stepped beyond the last
    // sample; an event added at or before its internal time would change a step taken without
    // it. nextQuietEventTime() is the first output time k * dt_out beyond both the last sample
    // and CVODE's internal time; addEvent(e) with e.t at or after it joins the schedule WITHOUT
    // re-initialising CVODE, so the run stays bit for bit the one that knew e from the start
    // (setEventSchedule re-initialises). Throws std::invalid_argument if e.t is earlier.
    double nextQuietEventTime() const;
    void addEvent(ScenarioEvent e);

    // Snapshot at time(). Not const: CVODE is re-initialised at time() with the
    // snapshot's state (as a continued live edit does), so this run and any restore of the
    // snapshot continue identically. Before the first sample (sampleIndex() == -1) nothing is
    // re-initialised (the solver is fresh anyway). Throws SimulationError on a failed run.
    SimulationSnapshot snapshot();
    // Continue from a snapshot (of this or any other Simulation): the run becomes exactly the
    // snapshotted one and its next advanceTo emits the samples the original emits after the
    // snapshot, bit for bit. Clears a failure. Solver statistics (steps, RHS calls, ...) count
    // from the restore; the event and contact counters are the snapshot's.
    void restore(const SimulationSnapshot& snap);

    double time() const;                 // time of the last emitted sample, s
    long sampleIndex() const;            // k of the last emitted sample (-1 before the first)
    double endTime() const;              // params t_end, s
    const Params& params() const;
    const ModelConstants& constants() const;
    const StateArray& state() const;     // state at time()
    bool inContact() const;
    bool failed() const;
    SolverStats stats() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

// Convenience: run params to t_end and return nothing but what the sink saw.
void runToEnd(const Params& params, SampleSink& sink);
// The same with timed events (validated first: throws std::invalid_argument).
void runToEnd(const Params& params, const std::vector<ScenarioEvent>& events, SampleSink& sink);

}  // namespace heavelab
