// Feed-forward design rules: the single-frequency rule and the spectrum-weighted design; equations
// in feedforward.h.
#include "model/physics/feedforward.h"

#include <cmath>
#include <numbers>

#include <Eigen/Dense>

#include "model/physics/heave.h"
#include "model/physics/vessel_rao.h"

namespace heavelab {

using C = std::complex<double>;

C feedForwardPlant(const Params& p, double omega, double ceq) {
    const C s(0.0, omega);
    // swash loop from x2 to x3 (its ks2 (1 + ks3 s) factor is what we solve for)
    const C swash = p[P::ks1] * s / (p[P::ms] * s * s + p[P::frs] * s + p[P::ks1] * p[P::ks4]);
    // pump with the (describing-function or statistical) damping of the quadratic loss
    const C pump = p[P::kp1] / (p[P::mp] * s * s + ceq * s + p[P::kp2]);
    C pade(1.0, 0.0);
    const double tau = p[P::tau_d];
    if (tau > 0.0) {
        const double a = tau / 2.0;
        const double b = tau * tau / 12.0;
        pade = (1.0 - a * s + b * s * s) / (1.0 + a * s + b * s * s);
    }
    return swash * pump * pade;
}

FeedForwardGains designFeedForwardAt(const Params& p, double omega, double ceq) {
    const C r = feedForwardPlant(p, omega, ceq);
    FeedForwardGains g;
    g.ks3 = std::tan(-std::arg(r)) / omega;
    g.ks2 = -1.0 / (std::abs(r) * std::sqrt(1.0 + (omega * g.ks3) * (omega * g.ks3)));
    return g;
}

FeedForwardGains designFeedForwardSingle(const Params& p) {
    const double wd = 2.0 * std::numbers::pi / p[P::heave_T];
    // describing function of the pump's quadratic loss at the design amplitude: the vessel's
    // heave amplitude |H(omega_d)| heave_amp
    const VesselRao* rao = p.vesselRao();
    const double amp = rao != nullptr ? raoAt(*rao, wd).amp * p[P::heave_amp] : p[P::heave_amp];
    const double ceq = 8.0 / (3.0 * std::numbers::pi) * p[P::frp] * amp * wd;
    return designFeedForwardAt(p, wd, ceq);
}

SpectrumSamples jonswapSamples(const Params& p, int n) {
    SpectrumSamples s;
    const double wmin = p[P::w_min];
    const double dw = (p[P::w_max] - wmin) / n;
    s.omega.reserve(static_cast<std::size_t>(n));
    s.weight.reserve(static_cast<std::size_t>(n));
    const VesselRao* rao = p.vesselRao();
    for (int i = 0; i < n; ++i) {
        const double w = wmin + (i + 0.5) * dw;
        s.omega.push_back(w);
        double weight = jonswapSpectrum(w, p[P::Hs], p[P::Tp], p[P::gamma]) * dw;
        if (rao != nullptr) {
            const double h = raoAt(*rao, w).amp;
            weight *= h * h;  // the heave spectrum S(omega) |H(omega)|^2
        }
        s.weight.push_back(weight);
    }
    return s;
}

double spectrumPumpDamping(const Params& p, const SpectrumSamples& s) {
    // E[v|v| v]/E[v^2] = E|v|^3/sigma^2 = 2 sqrt(2/pi) sigma for Gaussian v: the equivalent
    // viscous coefficient of frp v|v| (Booton's statistical linearisation)
    double var = 0.0;
    for (std::size_t i = 0; i < s.omega.size(); ++i) var += s.omega[i] * s.omega[i] * s.weight[i];
    return std::sqrt(8.0 / std::numbers::pi) * p[P::frp] * std::sqrt(var);
}

FeedForwardGains designFeedForwardOver(const Params& p, const SpectrumSamples& s, double ceq) {
    const std::size_t n = s.omega.size();
    double total = 0.0;
    for (double w : s.weight) total += w;
    if (!(total > 0.0)) return designFeedForwardSingle(p);
    // rows sqrt(w_i) [Re R_i, Re(j w R_i)] and sqrt(w_i) [Im R_i, Im(j w R_i)]; target -1 and 0
    // (1 + u R + v j w R = 0 is what a still rod end needs). Scaling by the total weight keeps the
    // columns of order one; it does not move the minimiser.
    Eigen::MatrixXd a(2 * n, 2);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(2 * n));
    for (std::size_t i = 0; i < n; ++i) {
        const double sw = std::sqrt(s.weight[i] / total);
        const C r = feedForwardPlant(p, s.omega[i], ceq);
        const C sr = C(0.0, s.omega[i]) * r;
        const auto re = static_cast<Eigen::Index>(2 * i);
        a(re, 0) = sw * r.real();
        a(re, 1) = sw * sr.real();
        a(re + 1, 0) = sw * r.imag();
        a(re + 1, 1) = sw * sr.imag();
        b(re) = -sw;
    }
    const Eigen::Vector2d uv = a.colPivHouseholderQr().solve(b);
    FeedForwardGains g;
    g.ks2 = uv(0);
    g.ks3 = uv(1) / uv(0);
    return g;
}

FeedForwardGains designFeedForwardSpectrum(const Params& p) {
    const SpectrumSamples s = jonswapSamples(p);
    return designFeedForwardOver(p, s, spectrumPumpDamping(p, s));
}

FeedForwardGains designFeedForward(const Params& p) {
    if (p.ffDesign() == FeedForwardDesign::kSpectrum && p.heaveType() == HeaveType::kJonswap &&
        p[P::Hs] > 0.0)
        return designFeedForwardSpectrum(p);
    return designFeedForwardSingle(p);
}

double feedForwardError(const Params& p, const SpectrumSamples& s, double ceq,
                        const FeedForwardGains& g) {
    double j = 0.0;
    for (std::size_t i = 0; i < s.omega.size(); ++i) {
        const C r = feedForwardPlant(p, s.omega[i], ceq);
        const C h = g.ks2 * (1.0 + g.ks3 * C(0.0, s.omega[i])) * r;
        j += s.weight[i] * std::norm(1.0 + h);
    }
    return j;
}

}  // namespace heavelab
