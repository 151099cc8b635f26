// Simulation: drives CVODE over the output grid t_k = k dt_out (spec 12.2, 13.1), locates bit
// lift-off / touch-down with root functions and re-initialises at each (spec 13.2), and applies
// parameter edits between advances (spec 9: edits that move the static balance restart).
#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "cvode_integrator.h"
#include "dynamics.h"
#include "heave.h"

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
}

void Simulation::reset() { reset(impl_->params); }

void Simulation::advanceTo(double tEnd, SampleSink& sink) {
    auto& m = *impl_;
    if (m.failed)
        throw SimulationError("the run stopped after a solver failure at t = " + timeText(m.t) +
                                  "; reset it before continuing",
                              m.t);
    const double dt = m.params[P::dt_out];
    if (m.k < 0) {
        m.k = 0;
        sink.onSample(m.makeSample());
    }
    StateArray y{};
    for (;;) {
        const long kNext = m.k + 1;
        const double tNext = static_cast<double>(kNext) * dt;
        if (tNext > tEnd + 1e-9 * dt) break;
        for (;;) {
            double tr = 0;
            StepResult r{};
            try {
                r = m.integ.advance(tNext, tr, y.data());
            } catch (const std::exception& e) {
                m.fail(std::string("solver failure: ") + e.what(), m.integ.currentTime());
            }
            m.exactHeave(tr, y.data());
            if (r == StepResult::kReachedTime) break;
            m.handleRoot(tr, y.data(), sink);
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
    const Balance& a = m.c.bal;
    const Balance& b = nc.bal;
    const bool rebalance = a.x9 != b.x9 || a.x11 != b.x11 || a.x13 != b.x13 || a.x15 != b.x15 ||
                           nc.sub != m.c.sub || params[P::dt_out] != m.params[P::dt_out] ||
                           params[P::heave_ramp] != m.params[P::heave_ramp] || m.failed;
    if (rebalance) {
        m.start(params, std::move(nc));
        return EditEffect::kRestarted;
    }
    if (m.k < 0) {
        // nothing emitted yet: start cleanly with the new parameters (no cross-fade needed)
        m.start(params, std::move(nc));
        return EditEffect::kContinued;
    }

    auto& x = m.x;
    if (nc.active && !m.c.active) {
        engageBumpless(nc, x);
    } else if (!nc.active) {
        for (int i : {kX3Swash, kX4SwashRate, kX5ActPos, kX6ActVel, kZ1Pade, kZ2Pade}) x[i] = 0.0;
    } else if (nc.pade && !m.c.pade) {
        // delay line starts in its ramp steady state: z2 = x3', z1 = x3 - a x3'
        x[kZ2Pade] = x[kX4SwashRate];
        x[kZ1Pade] = x[kX3Swash] - nc.padeA * x[kX4SwashRate];
    }
    if (!nc.pade) x[kZ1Pade] = x[kZ2Pade] = 0.0;
    if (anyHeaveKeyChanged(m.params, params)) {
        // cross-fade to the new sea over one (new) wave period so the heave stays C2
        const double blend = params.heaveType() == HeaveType::kRegular ? params[P::heave_T] : params[P::Tp];
        m.heave.blendTo(params, m.t, blend);
    }
    const bool newSettings = solverSettingsChanged(m.params, params);
    m.params = params;
    m.c = std::move(nc);
    m.contact = m.contactOf(x.data());
    if (newSettings) {
        m.integ.init(m.t, x.data(), settingsOf(params));  // statistics restart with the settings
    } else {
        m.integ.reinit(m.t, x.data());
    }
    ++m.reinits;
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

void runToEnd(const Params& params, SampleSink& sink) {
    Simulation sim(params);
    sim.advanceTo(params[P::t_end], sink);
}

}  // namespace heavelab
