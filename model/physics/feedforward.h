// Feed-forward design rules for ks2, ks3 (used by ff_autotune and the GUI's "Retune").
//
// Chain heave x1 -> actuator x5, linearised (docs/model.md, section "Feed-forward chain and
// design rule"), s = j omega:
//   X5/X1 = H(s) = ks2 (1 + ks3 s) R(s),
//   R = [ks1 s/(ms s^2 + frs s + ks1 ks4)] [kp1/(mp s^2 + c_eq s + kp2)] P(s),
//   P(s) = (1 - a s + b s^2)/(1 + a s + b s^2), a = tau_d/2, b = tau_d^2/12 (P = 1 for tau_d = 0).
// The rod end moves by x1 + x5 = (1 + H) x1; the compensator follows the rod end through k_h.
//
// "single", omega_d = 2 pi/heave_T, c_eq = (8/(3 pi)) frp X omega_d, X = |H_vessel(omega_d)|
// heave_amp the heave amplitude (X = heave_amp for vessel = none):
//   ks3 = tan(-arg R)/omega_d,  ks2 = -1/(|R| sqrt(1 + (omega_d ks3)^2)),  i.e. H(j omega_d) = -1.
//
// "spectrum" (JONSWAP sea only; docs/model.md, section "Feed-forward for irregular seas"):
// minimise the rod-end variance
//   J = int_{w_min}^{w_max} S(omega) |1 + H(j omega)|^2 d omega                      (m^2)
// with S the heave spectrum: the JONSWAP wave spectrum of heave.h (Hs, Tp, gamma) times
// |H_vessel(omega)|^2 of the vessel's RAO (vessel_rao.h; 1 for vessel = none). 1 + H = 1 + u R + v s R is
// affine in (u, v) = (ks2, ks2 ks3), so J is a quadratic form in (u, v): a weighted real linear
// least-squares problem, solved exactly (Eigen QR); then ks2 = u, ks3 = v/u. The pump's quadratic
// loss frp x6|x6| is replaced by its statistical linearisation for a Gaussian actuator velocity
// (x6 ~ -x1', sigma_v^2 = int omega^2 S d omega): c_eq = sqrt(8/pi) frp sigma_v  (1/s).
// The integral is a midpoint rule on kSpectrumGridPoints bins of [w_min, w_max].
#pragma once

#include <complex>
#include <span>
#include <vector>

#include "model/physics/params.h"

namespace heavelab {

struct FeedForwardGains {
    double ks2 = 0;  // -
    double ks3 = 0;  // s
};

// The rule ff_design selects: the single-frequency rule for "single" or a regular sea; the
// spectrum design for "spectrum" under heave_type = jonswap (with Hs > 0; Hs = 0 has no sea to
// weigh, so the single-frequency rule applies).
FeedForwardGains designFeedForward(const Params& p);
// The single-frequency rule (design frequency 2 pi/heave_T, amplitude heave_amp).
FeedForwardGains designFeedForwardSingle(const Params& p);
// The single-frequency rule at frequency omega (rad/s), pump damping c_eq (1/s): H(j omega) = -1.
FeedForwardGains designFeedForwardAt(const Params& p, double omega, double ceq);
// Spectrum design over the JONSWAP sea of p (Hs, Tp, gamma, w_min, w_max), whatever heave_type.
FeedForwardGains designFeedForwardSpectrum(const Params& p);

// R(j omega) of the header: the chain without the ks2 (1 + ks3 s) factor. omega rad/s, ceq 1/s.
std::complex<double> feedForwardPlant(const Params& p, double omega, double ceq);

// A sampled heave spectrum: bin centres omega_i (rad/s) and weights S(omega_i) |H(omega_i)|^2
// d_omega (m^2).
struct SpectrumSamples {
    std::vector<double> omega;
    std::vector<double> weight;
};
inline constexpr int kSpectrumGridPoints = 2000;
SpectrumSamples jonswapSamples(const Params& p, int n = kSpectrumGridPoints);
// c_eq = sqrt(8/pi) frp sigma_v, sigma_v^2 = sum omega_i^2 weight_i (1/s).
double spectrumPumpDamping(const Params& p, const SpectrumSamples& s);
// Least-squares design over any sampled spectrum (used by the JONSWAP design and the tests).
// Falls back to designFeedForwardSingle(p) if the weights are all zero (no sea to weigh).
FeedForwardGains designFeedForwardOver(const Params& p, const SpectrumSamples& s, double ceq);
// J = sum weight_i |1 + ks2 (1 + ks3 j omega_i) R(j omega_i)|^2 (m^2).
double feedForwardError(const Params& p, const SpectrumSamples& s, double ceq,
                        const FeedForwardGains& g);

}  // namespace heavelab
