// Simulation: drives CVODE over the output grid t_k = k dt_out, locates bit lift-off and
// touch-down with root functions and re-initialises at each, and applies parameter edits
// between advances (edits that move the static balance restart the run at t = 0). The run's
// mutable state is one SimulationState (simulation_state.h); a snapshot is a copy of it.
#include "model/run/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "model/physics/dynamics.h"
#include "model/run/continued_edit.h"
#include "model/solver/cvode_integrator.h"

namespace heavelab {
namespace {

// An event this many output steps or less from a sample time is applied at the sample (the
// tolerance of the output grid's own end test).
constexpr double kEventSnap = 1e-9;

double snapToSample(double t, double dt) {
    const double sample = std::round(t / dt) * dt;  // k * dt, as the output grid computes it
    return std::abs(t - sample) <= kEventSnap * dt ? sample : t;
}

// Contact-event storm guard: more roots than this per simulated second is chattering.
constexpr long kMaxRootsPerSecond = 2000;

std::string timeText(double t) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.4f s", t);
    return buf;
}

}  // namespace

struct Simulation::Impl : OdeSystem {
    SimulationState run;
    CvodeIntegrator integ{kStateSize, kWitnessCount, *this};

    // x1, x2 are the prescribed vessel heave z_h(t), z_h'(t). Integrating them from
    // a_h left a constant velocity error of ~1.6e-8 m/s at rtol 1e-8, i.e. a vessel position
    // that walked off by ~1.6e-5 m per 1000 s and with it the compensator and the mean bit load
    // (-0.1 kN over 24 000 s). So the RHS reads the analytic heave instead of the integrated
    // states, and the emitted states are overwritten with it (exactHeave); the CVODE copies of
    // x1, x2 still integrate z_h', z_h'' but no longer feed back.
    int rhs(double tt, const double* y, double* yd) override {
        const HeaveSample h = run.heave.eval(tt);
        const StateArray xs = withHeave(y, h);
        return calcRhs(run.constants, h, xs.data(), yd);
    }
    int jacobian(double tt, const double* y, double* jac) override {
        const StateArray xs = withHeave(y, run.heave.eval(tt));
        calcJacobian(run.constants, xs.data(), jac);
        // the RHS does not depend on the integrated x1, x2: their columns are zero
        std::fill(jac, jac + 2 * kStateSize, 0.0);
        return 0;
    }
    // CVODE's state with x1, x2 replaced by the analytic heave
    static StateArray withHeave(const double* y, const HeaveSample& h) {
        StateArray xs;
        std::copy(y, y + kStateSize, xs.begin());
        xs[kX1HeavePos] = h.z;
        xs[kX2HeaveVel] = h.zd;
        return xs;
    }
    void exactHeave(double tt, double* y) const {
        const HeaveSample h = run.heave.eval(tt);
        y[kX1HeavePos] = h.z;
        y[kX2HeaveVel] = h.zd;
    }
    int witnesses(double /*tt*/, const double* y, double* g) override {
        calcWitnesses(run.constants, y, g);
        return 0;
    }

    bool contactOf(const double* y) const {
        double g[kWitnessCount];
        calcWitnesses(run.constants, y, g);
        return g[0] > 0.0 && g[1] > 0.0;
    }

    Sample makeSample() const { return {run.t, run.x, calcSignals(run.constants, run.x.data())}; }

    // A fresh run at t = 0 at the balanced equilibrium; the event schedule is kept as it is.
    void start(const Params& p, ModelConstants mc) {
        EventSchedule schedule = std::move(run.schedule);
        run = SimulationState{};
        run.schedule = std::move(schedule);
        run.params = p;
        run.constants = std::move(mc);
        run.heave = HeaveInput(run.params);
        const HeaveSample h0 = run.heave.eval(0.0);
        run.x = equilibriumState(run.constants, h0.z, h0.zd);
        run.contact = contactOf(run.x.data());
        integ.init(0.0, run.x.data(), settingsOf(run.params));
    }

    // A continued edit (no re-balance) at time tt with state xs (the last sample's, or the state
    // at an event time): the actuator chain and Pade line adapted (continued_edit.h), a new sea
    // cross-faded, and CVODE re-initialised at tt.
    void continueWith(const Params& np, ModelConstants nc, double tt, StateArray& xs) {
        trapGas(np, nc, xs);
        adaptStateToEdit(run.constants, nc, xs);
        if (anyHeaveKeyChanged(run.params, np)) {
            // cross-fade to the new sea over one (new) wave period so the heave stays C2
            const double blend = np.heaveType() == HeaveType::kRegular ? np[P::heave_T] : np[P::Tp];
            run.heave.blendTo(np, tt, blend);
        }
        const bool newSettings = solverSettingsChanged(run.params, np);
        run.params = np;
        run.constants = std::move(nc);
        run.contact = contactOf(xs.data());
        if (newSettings) {
            integ.init(tt, xs.data(), settingsOf(run.params));  // statistics restart with the settings
        } else {
            integ.reinit(tt, xs.data());
        }
        ++run.reinits;
    }

    // The gas state across a continued edit: a change of V0 traps the gas at its present
    // pressure (continued_edit.h), an explicit p0 ends any trapped state, else it carries on.
    // Throws std::invalid_argument before anything of the run has changed.
    void trapGas(const Params& np, ModelConstants& nc, const StateArray& xs) {
        if (np.overrideOf(P::p0) != run.params.overrideOf(P::p0))
            run.trappedP0.reset();
        else if (np[P::V0] != run.params[P::V0])
            run.trappedP0 = trappedGasPressure(run.constants, nc, xs);
        if (run.trappedP0) setGasPressure(nc, *run.trappedP0);
    }

    // Applies every scheduled event with t <= te (within kEventSnap output steps) to the state
    // y at te (events.h). Before the first sample (k < 0) the run simply starts with the new
    // parameters, as setParams does.
    void applyDueEvents(double te, StateArray& y, SampleSink& sink) {
        while (const ScenarioEvent* e = run.schedule.next()) {
            if (e->t > te + kEventSnap * run.params[P::dt_out]) break;
            Params np;
            ModelConstants nc;
            try {
                np = applyEvent(run.params, *e);
                np.validate();
                nc = buildModelConstants(np);
            } catch (const std::exception& err) {
                fail("event at " + timeText(e->t) + ": " + err.what(), te);
            }
            if (editRestartsRun(run.params, run.constants, np, nc))
                fail("event at " + timeText(e->t) +
                         " moves the static balance; an event may only change keys that continue the run",
                     te);
            run.schedule.markApplied();
            if (run.k < 0) {
                start(np, std::move(nc));
                y = run.x;
            } else {
                try {
                    continueWith(np, std::move(nc), te, y);
                } catch (const std::invalid_argument& err) {
                    fail("event at " + timeText(e->t) + ": " + err.what(), te);
                }
            }
            sink.onScheduledEvent(*e, te);
        }
    }

    [[noreturn]] void fail(const std::string& what, double when) {
        run.failed = true;
        throw SimulationError(what + " at t = " + timeText(when), when);
    }

    // A root of g[0] (penetration) or g[1] (force argument) at tr with state y.
    void handleRoot(double tr, const double* y, SampleSink& sink) {
        ++run.roots;
        if (tr - run.rootWindowStart > 1.0) {
            run.rootWindowStart = tr;
            run.rootsThisSecond = 0;
        }
        if (++run.rootsThisSecond > kMaxRootsPerSecond)
            fail("bit contact is chattering (more than " + std::to_string(kMaxRootsPerSecond) +
                     " contact roots in one simulated second); check k6, c6 and W_bit",
                 tr);
        int dir[kWitnessCount] = {0, 0};
        integ.rootInfo(dir);
        double g[kWitnessCount];
        calcWitnesses(run.constants, y, g);
        // at the root the crossing function is ~0: its side after the root is its direction
        for (int i = 0; i < kWitnessCount; ++i)
            if (dir[i] != 0) g[i] = dir[i];
        const bool now = g[0] > 0.0 && g[1] > 0.0;
        if (now != run.contact) {
            run.contact = now;
            ContactEvent e{tr, now ? ContactEvent::Kind::kTouchDown : ContactEvent::Kind::kLiftOff};
            (now ? run.touchDowns : run.liftOffs)++;
            sink.onEvent(e);
        }
        // restart the BDF history so no step straddles the kink of F_c
        integ.reinit(tr, y);
        ++run.reinits;
    }
};

Simulation::Simulation(const Params& params) : impl_(std::make_unique<Impl>()) { reset(params); }
Simulation::~Simulation() = default;

void Simulation::reset(const Params& params) {
    ModelConstants mc = buildModelConstants(params);  // throws before touching the run
    impl_->start(params, std::move(mc));
    impl_->run.schedule.rewind();
}

void Simulation::setEventSchedule(EventSchedule schedule) {
    auto& m = *impl_;
    SimulationState& r = m.run;
    r.schedule = std::move(schedule);
    r.schedule.rewind();
    // events at or before the last emitted sample are past (an event at t = 0 before the first
    // sample is not: it applies when the run starts)
    while (const ScenarioEvent* e = r.schedule.next()) {
        if (r.k < 0 || e->t > r.t) break;
        r.schedule.markApplied();
    }
    // CVODE may have stepped beyond the last sample; restart it there so that the stop time of
    // the next event is never behind it
    if (r.k >= 0 && r.schedule.next() != nullptr && !r.failed) {
        m.integ.reinit(r.t, r.x.data());
        ++r.reinits;
    }
}

const EventSchedule& Simulation::eventSchedule() const { return impl_->run.schedule; }

double Simulation::nextQuietEventTime() const {
    const SimulationState& r = impl_->run;
    const double dt = r.params[P::dt_out];
    if (r.k < 0) return 0.0;  // nothing integrated yet: any time is quiet
    const double tSolver = std::max(r.t, impl_->integ.currentTime());
    long k = static_cast<long>(std::floor(tSolver / dt)) + 1;
    if (k <= r.k) k = r.k + 1;
    while (static_cast<double>(k) * dt <= tSolver) ++k;  // strictly beyond CVODE's time
    return static_cast<double>(k) * dt;
}

void Simulation::addEvent(ScenarioEvent e) {
    SimulationState& r = impl_->run;
    const double earliest = nextQuietEventTime();
    if (!(e.t >= earliest))
        throw std::invalid_argument("event at t = " + timeText(e.t) + " is before the earliest quiet time " +
                                    timeText(earliest));
    // every applied event is at or before time() < e.t, so it stays applied after the stable sort
    const std::size_t applied = r.schedule.appliedCount();
    std::vector<ScenarioEvent> all = r.schedule.events();
    all.push_back(std::move(e));
    r.schedule = EventSchedule(std::move(all));
    for (std::size_t i = 0; i < applied; ++i) r.schedule.markApplied();
}

void Simulation::reset() { reset(impl_->run.params); }

void Simulation::advanceTo(double tEnd, SampleSink& sink) {
    auto& m = *impl_;
    SimulationState& r = m.run;
    if (r.failed)
        throw SimulationError("the run stopped after a solver failure at t = " + timeText(r.t) +
                                  "; reset it before continuing",
                              r.t);
    const double dt = r.params[P::dt_out];
    StateArray y{};
    if (r.k < 0) {
        y = r.x;
        m.applyDueEvents(0.0, y, sink);  // events at t = 0 precede the first sample
        r.k = 0;
        sink.onSample(m.makeSample());
    }
    for (;;) {
        const long kNext = r.k + 1;
        const double tNext = static_cast<double>(kNext) * dt;
        if (tNext > tEnd + 1e-9 * dt) break;
        for (;;) {
            double tr = 0;
            StepResult res{};
            // A pending event is a CVODE stop time from the moment it is next, so no internal
            // step ever passes it; without events the call has no stop time at all.
            const ScenarioEvent* ev = r.schedule.next();
            // an event within rounding of a sample time (1.4 s vs 280 * 0.005 s, one ulp
            // apart) is at that sample, also as the stop time: stepping the ulp between them is
            // no step for CVODE
            const double evT = ev == nullptr ? 0.0 : snapToSample(ev->t, dt);
            const bool evHere = ev != nullptr && evT <= tNext;
            const double target = evHere ? evT : tNext;
            try {
                res = ev != nullptr ? m.integ.advance(target, tr, y.data(), evT)
                                    : m.integ.advance(tNext, tr, y.data());
            } catch (const std::exception& e) {
                m.fail(std::string("solver failure: ") + e.what(), m.integ.currentTime());
            }
            m.exactHeave(tr, y.data());
            if (res == StepResult::kRoot) {
                m.handleRoot(tr, y.data(), sink);
                continue;
            }
            if (!evHere) break;
            m.applyDueEvents(evT, y, sink);  // events at t apply before the sample at t
            if (target >= tNext) break;
        }
        if (!std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); }))
            m.fail("the state became non-finite (NaN or infinity)", tNext);
        r.x = y;
        r.t = tNext;
        r.k = kNext;
        sink.onSample(m.makeSample());
    }
}

EditEffect Simulation::setParams(const Params& params) {
    auto& m = *impl_;
    SimulationState& r = m.run;
    if (params == r.params) return EditEffect::kNone;
    ModelConstants nc = buildModelConstants(params);  // throws: run unchanged
    const bool rebalance = editRestartsRun(r.params, r.constants, params, nc) || r.failed;
    if (rebalance) {
        m.start(params, std::move(nc));
        r.schedule.rewind();  // the run starts again at t = 0: so do its events
        return EditEffect::kRestarted;
    }
    if (r.k < 0) {
        // nothing emitted yet: start cleanly with the new parameters (no cross-fade needed)
        m.start(params, std::move(nc));
        return EditEffect::kContinued;
    }

    m.continueWith(params, std::move(nc), r.t, r.x);
    return EditEffect::kContinued;
}

double Simulation::time() const { return impl_->run.t; }
long Simulation::sampleIndex() const { return impl_->run.k; }
double Simulation::endTime() const { return impl_->run.params[P::t_end]; }
const Params& Simulation::params() const { return impl_->run.params; }
const ModelConstants& Simulation::constants() const { return impl_->run.constants; }
const StateArray& Simulation::state() const { return impl_->run.x; }
bool Simulation::inContact() const { return impl_->run.contact; }
bool Simulation::failed() const { return impl_->run.failed; }

SolverStats Simulation::stats() const {
    const SimulationState& r = impl_->run;
    const IntegratorStats is = impl_->integ.stats();
    SolverStats s;
    s.steps = is.steps;
    s.rhsEvals = is.rhsEvals;
    s.jacEvals = is.jacEvals;
    s.linSetups = is.linSetups;
    s.errTestFails = is.errTestFails;
    s.nonlinConvFails = is.nonlinConvFails;
    s.roots = r.roots;
    s.liftOffs = r.liftOffs;
    s.touchDowns = r.touchDowns;
    s.reinits = r.reinits;
    return s;
}

// CVODE's history cannot be copied, so a snapshot restarts it at the snapshot instant here as
// well; original and restored then share a fresh solver start.
SimulationSnapshot Simulation::snapshot() {
    auto& m = *impl_;
    SimulationState& r = m.run;
    if (r.failed)
        throw SimulationError("cannot snapshot a run that stopped after a solver failure at t = " +
                                  timeText(r.t),
                              r.t);
    if (r.k >= 0) {
        m.integ.reinit(r.t, r.x.data());
        ++r.reinits;
    }
    return r;
}

void Simulation::restore(const SimulationSnapshot& s) {
    auto& m = *impl_;
    m.run = s;  // s.failed is false: failed runs are never snapshotted
    // init (not reinit): the tolerances and max step are the snapshot's, whatever this object ran
    // with; CVodeReInit + the same settings is the fresh start the original made at s.t
    m.integ.init(s.k >= 0 ? s.t : 0.0, s.x.data(), settingsOf(s.params));
}

void runToEnd(const Params& params, SampleSink& sink) {
    Simulation sim(params);
    sim.advanceTo(params[P::t_end], sink);
}

void runToEnd(const Params& params, const std::vector<ScenarioEvent>& events, SampleSink& sink) {
    validateEvents(params, events);
    Simulation sim(params);
    sim.setEventSchedule(EventSchedule(events));
    sim.advanceTo(params[P::t_end], sink);
}

}  // namespace heavelab
