// Feed-forward design rule of model-spec 6.3; equations in feedforward.h.
#include "feedforward.h"

#include <cmath>
#include <complex>
#include <numbers>

namespace heavelab {

FeedForwardGains designFeedForward(const Params& p) {
    using C = std::complex<double>;
    const double wd = 2.0 * std::numbers::pi / p[P::heave_T];
    const C s(0.0, wd);
    // swash loop from x2 to x3 (its ks2 (1 + ks3 s) factor is what we solve for)
    const C swash = p[P::ks1] * s / (p[P::ms] * s * s + p[P::frs] * s + p[P::ks1] * p[P::ks4]);
    // pump with the describing-function damping of the quadratic loss at the design amplitude
    const double ceq = 8.0 / (3.0 * std::numbers::pi) * p[P::frp] * p[P::heave_amp] * wd;
    const C pump = p[P::kp1] / (p[P::mp] * s * s + ceq * s + p[P::kp2]);
    C pade(1.0, 0.0);
    const double tau = p[P::tau_d];
    if (tau > 0.0) {
        const double a = tau / 2.0;
        const double b = tau * tau / 12.0;
        pade = (1.0 - a * s + b * s * s) / (1.0 + a * s + b * s * s);
    }
    const C r = swash * pump * pade;
    FeedForwardGains g;
    g.ks3 = std::tan(-std::arg(r)) / wd;
    g.ks2 = -1.0 / (std::abs(r) * std::sqrt(1.0 + (wd * g.ks3) * (wd * g.ks3)));
    return g;
}

}  // namespace heavelab
