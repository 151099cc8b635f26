// The small-signal model against the full nonlinear time-domain model where they must
// agree: Coulomb friction off (F1 = F3 = 0), mud drag off (Cf_drag = 0), small amplitude (the
// air spring and the pump's quadratic loss are then linear to well below 0.1 %). A long
// sinusoidal run is integrated by CVODE, and the steady-state fundamental of each output is
// fitted by least squares over whole periods at the end of the run (basis 1, t, cos, sin; the
// t term absorbs what is left of the 60 s washout transient). The complex ratio output/input
// must match H(j w) to 1 % (|dH|/|H| < 0.01 bounds both the magnitude and the phase, 0.57 deg).
//
// heave: through Simulation (the product path) where 1/f is an allowed heave_T (3-30 s); at 1
// and 2 Hz, whose periods heave_T does not allow, through the same calcRhs/CVODE with a test
// HeaveInput. seal_force: the model has no force input, so a test-only OdeSystem adds
// f(t)/m1 to the compensator row of calcRhs (nothing is added to the product RHS).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <vector>

#include <Eigen/Dense>

#include "model/solver/cvode_integrator.h"
#include "model/physics/dynamics.h"
#include "model/analysis/frequency_response.h"
#include "model/physics/heave.h"
#include "model/analysis/linear_model.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;
using Cd = std::complex<double>;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kHeaveAmp = 1e-3;  // m
// At 1-2 Hz the pump is within an octave of its 4 Hz resonance, where the phase of
// kp1/(kp2 - w^2 + j c_eq w) is most sensitive to c_eq; the describing function's c_eq
// (8/(3 pi) frp X w, the design rule) assumes an actuator rate X w, which the actuator there exceeds.
// That error is proportional to X (0.8 % at 2 Hz with X = 1 mm), so the fast runs use less.
constexpr double kHeaveAmpFast = 2e-4;  // m
constexpr double kForceAmp = 100.0;     // N
const std::vector<const char*> kOutputs{"bit_load", "rope_load", "stroke", "hook_load"};

Params smallSignalParams(const char* id) {
    Params p = presetById(id).params;
    p.set(P::F1, 0.0);
    p.set(P::F3, 0.0);
    p.set(P::Cf_drag, 0.0);
    p.set(P::heave_amp, kHeaveAmp);
    p.set(P::rtol, 1e-10);
    p.set(P::atol, 1e-12);
    return p;
}

// Samples of the compared signals at the end of a run.
struct Record {
    std::vector<double> t;
    std::vector<std::vector<double>> y;  // one vector per kOutputs entry
    void add(double time, const Signals& s) {
        t.push_back(time);
        y.resize(kOutputs.size());
        const double v[] = {s.bitLoad, s.ropeLoad, s.stroke, s.hookLoad};
        for (std::size_t i = 0; i < kOutputs.size(); ++i) y[i].push_back(v[i]);
    }
};

// Y such that y ~ c0 + c1 t + Re(Y e^{j w t}).
Cd fitPhasor(const std::vector<double>& t, const std::vector<double>& y, double w) {
    const auto n = static_cast<Eigen::Index>(t.size());
    Eigen::MatrixXd basis(n, 4);
    Eigen::VectorXd rhs(n);
    const double tc = 0.5 * (t.front() + t.back());
    for (Eigen::Index k = 0; k < n; ++k) {
        const double tk = t[static_cast<std::size_t>(k)];
        basis(k, 0) = 1.0;
        basis(k, 1) = tk - tc;
        basis(k, 2) = std::cos(w * tk);
        basis(k, 3) = std::sin(w * tk);
        rhs(k) = y[static_cast<std::size_t>(k)];
    }
    const Eigen::Vector4d c = basis.colPivHouseholderQr().solve(rhs);
    return {c(2), -c(3)};  // a cos + b sin = Re((a - j b) e^{j w t})
}

// Window: the last whole periods covering at least 100 s (and at least 20 periods).
struct Window {
    double t0, t1;
};
Window windowFor(double f, double tEnd) {
    const double period = 1.0 / f;
    const double periods = std::max(20.0, std::ceil(100.0 / period));
    return {tEnd - periods * period, tEnd};
}

class WindowSink : public SampleSink {
  public:
    explicit WindowSink(double t0) : t0_(t0) {}
    void onSample(const Sample& s) override {
        if (s.t >= t0_ - 1e-9) rec.add(s.t, s.s);
    }
    Record rec;

  private:
    double t0_;
};

// Test-only ODE: the product RHS plus an optional force F(t) = r(t) F0 sin(w t) on m1.
class ForcedModel : public OdeSystem {
  public:
    ForcedModel(const ModelConstants& c, HeaveInput heave, double force, double w, double ramp)
        : c_(c), heave_(std::move(heave)), force_(force), w_(w), ramp_(ramp) {}
    int rhs(double t, const double* x, double* xd) override {
        const int rc = calcRhs(c_, heave_, t, x, xd);
        xd[kX8CompVel] += smootherstep(t, ramp_).z * force_ * std::sin(w_ * t) * c_.invM1;
        return rc;
    }
    int jacobian(double, const double* x, double* jac) override {
        calcJacobian(c_, x, jac);
        return 0;
    }
    int witnesses(double, const double*, double*) override { return 0; }

  private:
    const ModelConstants& c_;
    HeaveInput heave_;
    double force_, w_, ramp_;
};

// Compares the fitted phasors with H; prints the errors (they go into the README/report).
double compare(const char* label, const LinearModel& m, const char* input, double f,
               const Record& rec, Cd inputPhasor) {
    const auto h = transferAt(m, m.inputIndex(input), f);
    double worst = 0;
    for (std::size_t i = 0; i < kOutputs.size(); ++i) {
        const Cd hLin = h[static_cast<std::size_t>(m.outputIndex(kOutputs[i]))];
        const Cd hTd = fitPhasor(rec.t, rec.y[i], 2 * kPi * f) / inputPhasor;
        const double err = std::abs(hTd - hLin) / std::abs(hLin);
        const double dMag = std::abs(hTd) / std::abs(hLin) - 1.0;
        const double dPh = std::arg(hTd / hLin) * 180.0 / kPi;
        std::printf(
            "  %-3s %-10s f %5.3f Hz  %-9s |H| %-11.5g  d|H| %+9.2e  dphase %+8.4f deg  |dH|/|H| "
            "%.2e\n",
            label, input, f, kOutputs[i], std::abs(hLin), dMag, dPh, err);
        EXPECT_LT(err, 0.01) << label << ' ' << input << ' ' << kOutputs[i] << " at " << f << " Hz";
        worst = std::max(worst, err);
    }
    return worst;
}

// Heave through Simulation (1/f an allowed heave_T).
void heaveViaSimulation(const char* id, double f) {
    Params p = smallSignalParams(id);
    p.set(P::heave_T, 1.0 / f);
    p.set(P::heave_ramp, std::min(600.0, 2.0 / f));
    const double tEnd = 1.0 / f >= 15 ? 600.0 : 400.0;  // the washout (60 s) must die out
    p.set(P::t_end, tEnd);
    const Window w = windowFor(f, tEnd);
    const LinearModel m = buildLinearModel(p);
    Simulation sim(p);
    WindowSink sink(w.t0);
    sim.advanceTo(tEnd - 0.5 * p[P::dt_out], sink);  // [t0, t_end): whole periods
    // z_h = X sin(w t) = Re(-j X e^{j w t})
    compare(id, m, "heave", f, sink.rec, Cd(0.0, -kHeaveAmp));
}

// Heave at a frequency heave_T cannot express, or a force on m1, through calcRhs + CVODE.
void viaTestOde(const char* id, const char* input, double f) {
    const bool heave = std::string_view(input) == "heave";
    Params p = smallSignalParams(id);
    const ModelConstants c = buildModelConstants(p);
    Params hp = p;
    hp.setRaw(P::heave_T, 1.0 / f);  // test heave only: outside the user range [3, 30] s
    hp.setRaw(P::heave_amp, heave ? kHeaveAmpFast : 0.0);
    const double ramp = std::max(2.0 / f, 10.0);
    hp.setRaw(P::heave_ramp, ramp);
    ForcedModel ode(c, HeaveInput(hp), heave ? 0.0 : kForceAmp, 2 * kPi * f, ramp);
    // describing functions evaluated at the frequency actually driven (they are tiny at X = 1 mm)
    LinearOptions opt;
    opt.omegaD = 2 * kPi * f;
    opt.amplitude = kHeaveAmpFast;
    const LinearModel m = buildLinearModel(p, opt);

    CvodeIntegrator integ(kStateSize, 0, ode);
    IntegratorSettings s;
    s.rtol = p[P::rtol];
    s.atol = p[P::atol];
    s.maxStep = std::min(0.05, 0.02 / f);
    StateArray x = equilibriumState(c, 0.0, 0.0);
    integ.init(0.0, x.data(), s);
    const double tEnd = std::max(400.0, 200.0 + 20.0 / f);  // transients gone, >= 20 periods
    const Window w = windowFor(f, tEnd);
    const double dt = 1.0 / (f * 100.0);  // 100 samples per period
    Record rec;
    const long k0 = std::lround(w.t0 / dt);
    const long k1 = std::lround(w.t1 / dt);
    double tr = 0;
    for (long k = 1; k < k1; ++k) {
        integ.advance(static_cast<double>(k) * dt, tr, x.data());
        if (k >= k0) rec.add(static_cast<double>(k) * dt, calcSignals(c, x.data()));
    }
    compare(id, m, input, f, rec, heave ? Cd(0.0, -kHeaveAmpFast) : Cd(0.0, -kForceAmp));
}

}  // namespace

class HeaveAgreement : public ::testing::TestWithParam<std::tuple<const char*, double>> {};

TEST_P(HeaveAgreement, SinusoidalRunMatchesTheLinearModel) {
    const auto [id, f] = GetParam();
    if (1.0 / f >= 3.0 && 1.0 / f <= 30.0)
        heaveViaSimulation(id, f);
    else
        viaTestOde(id, "heave", f);
}

INSTANTIATE_TEST_SUITE_P(Frequencies, HeaveAgreement,
                         ::testing::Combine(::testing::Values("A3", "I1"),
                                            ::testing::Values(0.05, 0.1, 0.3, 1.0, 2.0)));

class SealForceAgreement : public ::testing::TestWithParam<std::tuple<const char*, double>> {};

TEST_P(SealForceAgreement, SinusoidalForceOnTheCompensatorMatchesTheLinearModel) {
    const auto [id, f] = GetParam();
    viaTestOde(id, "seal_force", f);
}

INSTANTIATE_TEST_SUITE_P(Frequencies, SealForceAgreement,
                         ::testing::Combine(::testing::Values("A3", "I1"),
                                            ::testing::Values(0.05, 0.3, 1.0, 1.9, 4.3)));
