// Simulation: drives CVODE over the output grid t_k = k dt_out (spec 12.2, 13.1), locates bit
// lift-off / touch-down with root functions and re-initialises at each (spec 13.2), and applies
// parameter edits between advances (spec 9: edits that move the static balance restart).
#include "model/run/simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "model/solver/cvode_integrator.h"
#include "model/physics/dynamics.h"
#include "model/run/events.h"
#include "model/physics/heave.h"

namespace heavelab {
namespace {

// Contact-event storm guard: more roots than this per simulated second is chattering.
constexpr long kMaxRootsPerSecond = 2000;

bool anyHeaveKeyChanged(const Params& a, const Params& b) {
    for (P k : {P::heave_type, P::heave_amp, P::heave_T, P::Hs, P::Tp, P::gamma, P::n_comp,
                P::w_min, P::w_max, P::seed})
        if (a[k] != b[k]) return true;
    return false;
}

bool solverSettingsChanged(const Params& a, const Params& b) {
    for (P k : {P::rtol, P::atol, P::max_step})
        if (a[k] != b[k]) return true;
    return false;
}

IntegratorSettings settingsOf(const Params& p) {
    IntegratorSettings s;
    s.rtol = p[P::rtol];
    s.atol = p[P::atol];
    s.maxStep = p[P::max_step];
    s.maxNumSteps = 100000;
    return s;
}

std::string timeText(double t) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.4f s", t);
    return buf;
}

// Switching the active system on mid-run: put the actuator chain in the steady state of a ramp
// at the current stroke rate r = x8 - x2, with the linkage unloaded (x1 + x5 = x7). Then
// nothing jumps; the feed-forward takes over within the swash time constant (~20 ms) and the
// washout (60 s) recentres the compensator.
void engageBumpless(const ModelConstants& c, StateArray& x) {
    const double r = x[kX8CompVel] - x[kX2HeaveVel];
    const double x5 = x[kX7CompPos] - x[kX1HeavePos];
    const double up = (c.kp2 * x5 + c.frp * r * std::abs(r)) / c.kp1;  // pump ramp balance
    x[kX5ActPos] = x5;
    x[kX6ActVel] = r;
    x[kX3Swash] = c.pade ? up + c.tau * r : up;  // u_p = x3 - tau z2 with z2 = r
    x[kX4SwashRate] = r;
    x[kZ2Pade] = c.pade ? r : 0.0;
    x[kZ1Pade] = c.pade ? x[kX3Swash] - c.padeA * r : 0.0;
}

}  // namespace

struct Simulation::Impl : OdeSystem {
    Params params;
    ModelConstants c;
    HeaveInput heave;
    StateArray x{};
    double t = 0;
    long k = -1;
    bool contact = true;
    bool failed = false;
    long roots = 0, liftOffs = 0, touchDowns = 0, reinits = 0;
    long rootsThisSecond = 0;
    double rootWindowStart = 0;
    CvodeIntegrator integ{kStateSize, kWitnessCount, *this};
    EventSchedule schedule;  // timed events (events.h); empty = the run of a live-edit-only user

    // x1, x2 are the prescribed vessel heave z_h(t), z_h'(t) (spec 3.1). Integrating them from
    // a_h left a constant velocity error of ~1.6e-8 m/s at rtol 1e-8, i.e. a vessel position
    // that walked off by ~1.6e-5 m per 1000 s and with it the compensator and the mean bit load
    // (-0.1 kN over 24 000 s). So the RHS reads the analytic heave instead of the integrated
    // states, and the emitted states are overwritten with it (exactHeave); the CVODE copies of
    // x1, x2 still integrate z_h', z_h'' but no longer feed back.
    int rhs(double tt, const double* y, double* yd) override {
        const HeaveSample h = heave.eval(tt);
        StateArray xs;
        std::copy(y, y + kStateSize, xs.begin());
        xs[kX1HeavePos] = h.z;
        xs[kX2HeaveVel] = h.zd;
        return calcRhs(c, h, xs.data(), yd);
    }
    int jacobian(double tt, const double* y, double* jac) override {
        const HeaveSample h = heave.eval(tt);
        StateArray xs;
        std::copy(y, y + kStateSize, xs.begin());
        xs[kX1HeavePos] = h.z;
        xs[kX2HeaveVel] = h.zd;
        calcJacobian(c, xs.data(), jac);
        // the RHS no longer depends on the integrated x1, x2: their columns are zero
        std::fill(jac, jac + 2 * kStateSize, 0.0);
        return 0;
    }
    void exactHeave(double tt, double* y) const {
        const HeaveSample h = heave.eval(tt);
        y[kX1HeavePos] = h.z;
        y[kX2HeaveVel] = h.zd;
    }
    int witnesses(double /*tt*/, const double* y, double* g) override {
        calcWitnesses(c, y, g);
        return 0;
    }

    bool contactOf(const double* y) const {
        double g[kWitnessCount];
        calcWitnesses(c, y, g);
        return g[0] > 0.0 && g[1] > 0.0;
    }

    Sample makeSample() const { return {t, x, calcSignals(c, x.data())}; }

    void start(const Params& p, ModelConstants mc) {
        params = p;
        c = std::move(mc);
        heave = HeaveInput(params);
        const HeaveSample h0 = heave.eval(0.0);
        x = equilibriumState(c, h0.z, h0.zd);
        t = 0;
        k = -1;
        failed = false;
        roots = liftOffs = touchDowns = reinits = 0;
        rootsThisSecond = 0;
        rootWindowStart = 0;
        contact = contactOf(x.data());
        integ.init(0.0, x.data(), settingsOf(params));
    }

    // A continued edit (no re-balance) at time tt with state x (the last sample's, or the state
    // at an event time): the actuator chain is engaged bumplessly or zeroed, the Pade line
    // started in its ramp steady state, a new sea cross-faded, and CVODE re-initialised at tt.
    void continueWith(const Params& np, ModelConstants nc, double tt, StateArray& xs) {
        if (nc.active && !c.active) {
            engageBumpless(nc, xs);
        } else if (!nc.active) {
            for (int i : {kX3Swash, kX4SwashRate, kX5ActPos, kX6ActVel, kZ1Pade, kZ2Pade}) xs[i] = 0.0;
        } else if (nc.pade && !c.pade) {
            // delay line starts in its ramp steady state: z2 = x3', z1 = x3 - a x3'
            xs[kZ2Pade] = xs[kX4SwashRate];
            xs[kZ1Pade] = xs[kX3Swash] - nc.padeA * xs[kX4SwashRate];
        }
        if (!nc.pade) xs[kZ1Pade] = xs[kZ2Pade] = 0.0;
        if (anyHeaveKeyChanged(params, np)) {
            // cross-fade to the new sea over one (new) wave period so the heave stays C2
            const double blend = np.heaveType() == HeaveType::kRegular ? np[P::heave_T] : np[P::Tp];
            heave.blendTo(np, tt, blend);
        }
        const bool newSettings = solverSettingsChanged(params, np);
        params = np;
        c = std::move(nc);
        contact = contactOf(xs.data());
        if (newSettings) {
            integ.init(tt, xs.data(), settingsOf(params));  // statistics restart with the settings
        } else {
            integ.reinit(tt, xs.data());
        }
        ++reinits;
    }

    // Applies every scheduled event with t <= te to the state y at te (spec: events.h). Before
    // the first sample (k < 0) the run simply starts with the new parameters, as setParams does.
    void applyDueEvents(double te, StateArray& y, SampleSink& sink) {
        while (const ScenarioEvent* e = schedule.next()) {
            if (e->t > te) break;
            Params np;
            ModelConstants nc;
            try {
                np = applyEvent(params, *e);
                np.validate();
                nc = buildModelConstants(np);
            } catch (const std::exception& err) {
                fail("event at " + timeText(e->t) + ": " + err.what(), te);
            }
            if (editRestartsRun(params, c, np, nc))
                fail("event at " + timeText(e->t) +
                         " moves the static balance; an event may only change keys that continue the run",
                     te);
            schedule.markApplied();
            if (k < 0) {
                start(np, std::move(nc));
                y = x;
            } else {
                continueWith(np, std::move(nc), te, y);
            }
            sink.onScheduledEvent(*e, te);
        }
    }

    [[noreturn]] void fail(const std::string& what, double when) {
        failed = true;
        throw SimulationError(what + " at t = " + timeText(when), when);
    }

    // A root of g[0] (penetration) or g[1] (force argument) at tr with state y.
    void handleRoot(double tr, const double* y, SampleSink& sink) {
        ++roots;
        if (tr - rootWindowStart > 1.0) {
            rootWindowStart = tr;
            rootsThisSecond = 0;
        }
        if (++rootsThisSecond > kMaxRootsPerSecond)
            fail("bit contact is chattering (more than " + std::to_string(kMaxRootsPerSecond) +
                     " contact roots in one simulated second); check k6, c6 and W_bit",
                 tr);
        int dir[kWitnessCount] = {0, 0};
        integ.rootInfo(dir);
        double g[kWitnessCount];
        calcWitnesses(c, y, g);
        // at the root the crossing function is ~0: its side after the root is its direction
        for (int i = 0; i < kWitnessCount; ++i)
            if (dir[i] != 0) g[i] = dir[i];
        const bool now = g[0] > 0.0 && g[1] > 0.0;
        if (now != contact) {
            contact = now;
            ContactEvent e{tr, now ? ContactEvent::Kind::kTouchDown : ContactEvent::Kind::kLiftOff};
            (now ? touchDowns : liftOffs)++;
            sink.onEvent(e);
        }
        // restart the BDF history so no step straddles the kink of F_c
        integ.reinit(tr, y);
        ++reinits;
    }
};

Simulation::Simulation(const Params& params) : impl_(std::make_unique<Impl>()) { reset(params); }
Simulation::~Simulation() = default;

void Simulation::reset(const Params& params) {
    ModelConstants mc = buildModelConstants(params);  // throws before touching the run
    impl_->start(params, std::move(mc));
    impl_->schedule.rewind();
}

void Simulation::setEventSchedule(EventSchedule schedule) {
    auto& m = *impl_;
    m.schedule = std::move(schedule);
    m.schedule.rewind();
    // events at or before the last emitted sample are past (an event at t = 0 before the first
    // sample is not: it applies when the run starts)
    while (const ScenarioEvent* e = m.schedule.next()) {
        if (m.k < 0 || e->t > m.t) break;
        m.schedule.markApplied();
    }
    // CVODE may have stepped beyond the last sample; restart it there so that the stop time of
    // the next event is never behind it
    if (m.k >= 0 && m.schedule.next() != nullptr && !m.failed) {
        m.integ.reinit(m.t, m.x.data());
        ++m.reinits;
    }
}

const EventSchedule& Simulation::eventSchedule() const { return impl_->schedule; }

double Simulation::nextQuietEventTime() const {
    const auto& m = *impl_;
    const double dt = m.params[P::dt_out];
    if (m.k < 0) return 0.0;  // nothing integrated yet: any time is quiet
    const double tSolver = std::max(m.t, m.integ.currentTime());
    long k = static_cast<long>(std::floor(tSolver / dt)) + 1;
    if (k <= m.k) k = m.k + 1;
    while (static_cast<double>(k) * dt <= tSolver) ++k;  // strictly beyond CVODE's time
    return static_cast<double>(k) * dt;
}

void Simulation::addEvent(ScenarioEvent e) {
    auto& m = *impl_;
    const double earliest = nextQuietEventTime();
    if (!(e.t >= earliest))
        throw std::invalid_argument("event at t = " + timeText(e.t) + " is before the earliest quiet time " +
                                    timeText(earliest));
    // every applied event is at or before time() < e.t, so it stays applied after the stable sort
    const std::size_t applied = m.schedule.appliedCount();
    std::vector<ScenarioEvent> all = m.schedule.events();
    all.push_back(std::move(e));
    m.schedule = EventSchedule(std::move(all));
    for (std::size_t i = 0; i < applied; ++i) m.schedule.markApplied();
}

void Simulation::reset() { reset(impl_->params); }

void Simulation::advanceTo(double tEnd, SampleSink& sink) {
    auto& m = *impl_;
    if (m.failed)
        throw SimulationError("the run stopped after a solver failure at t = " + timeText(m.t) +
                                  "; reset it before continuing",
                              m.t);
    const double dt = m.params[P::dt_out];
    StateArray y{};
    if (m.k < 0) {
        y = m.x;
        m.applyDueEvents(0.0, y, sink);  // events at t = 0 precede the first sample
        m.k = 0;
        sink.onSample(m.makeSample());
    }
    for (;;) {
        const long kNext = m.k + 1;
        const double tNext = static_cast<double>(kNext) * dt;
        if (tNext > tEnd + 1e-9 * dt) break;
        for (;;) {
            double tr = 0;
            StepResult r{};
            // A pending event is a CVODE stop time from the moment it is next, so no internal
            // step ever passes it; without events the call is exactly the one of version 1.
            const ScenarioEvent* ev = m.schedule.next();
            const bool evHere = ev != nullptr && ev->t <= tNext;
            const double target = evHere ? ev->t : tNext;
            try {
                r = ev != nullptr ? m.integ.advance(target, tr, y.data(), ev->t)
                                  : m.integ.advance(tNext, tr, y.data());
            } catch (const std::exception& e) {
                m.fail(std::string("solver failure: ") + e.what(), m.integ.currentTime());
            }
            m.exactHeave(tr, y.data());
            if (r == StepResult::kRoot) {
                m.handleRoot(tr, y.data(), sink);
                continue;
            }
            if (!evHere) break;
            m.applyDueEvents(ev->t, y, sink);  // events at t apply before the sample at t
            if (target >= tNext) break;
        }
        if (!std::all_of(y.begin(), y.end(), [](double v) { return std::isfinite(v); }))
            m.fail("the state became non-finite (NaN or infinity)", tNext);
        m.x = y;
        m.t = tNext;
        m.k = kNext;
        sink.onSample(m.makeSample());
    }
}

EditEffect Simulation::setParams(const Params& params) {
    auto& m = *impl_;
    if (params == m.params) return EditEffect::kNone;
    ModelConstants nc = buildModelConstants(params);  // throws: run unchanged
    const bool rebalance = editRestartsRun(m.params, m.c, params, nc) || m.failed;
    if (rebalance) {
        m.start(params, std::move(nc));
        m.schedule.rewind();  // the run starts again at t = 0: so do its events
        return EditEffect::kRestarted;
    }
    if (m.k < 0) {
        // nothing emitted yet: start cleanly with the new parameters (no cross-fade needed)
        m.start(params, std::move(nc));
        return EditEffect::kContinued;
    }

    m.continueWith(params, std::move(nc), m.t, m.x);
    return EditEffect::kContinued;
}

double Simulation::time() const { return impl_->t; }
long Simulation::sampleIndex() const { return impl_->k; }
double Simulation::endTime() const { return impl_->params[P::t_end]; }
const Params& Simulation::params() const { return impl_->params; }
const ModelConstants& Simulation::constants() const { return impl_->c; }
const StateArray& Simulation::state() const { return impl_->x; }
bool Simulation::inContact() const { return impl_->contact; }
bool Simulation::failed() const { return impl_->failed; }

SolverStats Simulation::stats() const {
    const auto& m = *impl_;
    const IntegratorStats is = m.integ.stats();
    SolverStats s;
    s.steps = is.steps;
    s.rhsEvals = is.rhsEvals;
    s.jacEvals = is.jacEvals;
    s.linSetups = is.linSetups;
    s.errTestFails = is.errTestFails;
    s.nonlinConvFails = is.nonlinConvFails;
    s.roots = m.roots;
    s.liftOffs = m.liftOffs;
    s.touchDowns = m.touchDowns;
    s.reinits = m.reinits;
    return s;
}

// Snapshots (issue 10): CVODE's history cannot be copied, so a snapshot restarts it at the
// snapshot instant here as well; original and restored then share a fresh solver start.
SimulationSnapshot Simulation::snapshot() {
    auto& m = *impl_;
    if (m.failed)
        throw SimulationError("cannot snapshot a run that stopped after a solver failure at t = " +
                                  timeText(m.t),
                              m.t);
    if (m.k >= 0) {
        m.integ.reinit(m.t, m.x.data());
        ++m.reinits;
    }
    SimulationSnapshot s;
    s.params = m.params;
    s.constants = m.c;
    s.heave = m.heave;
    s.x = m.x;
    s.t = m.t;
    s.k = m.k;
    s.contact = m.contact;
    s.schedule = m.schedule;
    s.roots = m.roots;
    s.liftOffs = m.liftOffs;
    s.touchDowns = m.touchDowns;
    s.reinits = m.reinits;
    s.rootsThisSecond = m.rootsThisSecond;
    s.rootWindowStart = m.rootWindowStart;
    return s;
}

void Simulation::restore(const SimulationSnapshot& s) {
    auto& m = *impl_;
    m.params = s.params;
    m.c = s.constants;
    m.heave = s.heave;
    m.x = s.x;
    m.t = s.t;
    m.k = s.k;
    m.contact = s.contact;
    m.failed = false;
    m.schedule = s.schedule;
    m.roots = s.roots;
    m.liftOffs = s.liftOffs;
    m.touchDowns = s.touchDowns;
    m.reinits = s.reinits;
    m.rootsThisSecond = s.rootsThisSecond;
    m.rootWindowStart = s.rootWindowStart;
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
