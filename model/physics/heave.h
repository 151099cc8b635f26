// Vessel heave input (docs/model.md, section "Heave input"; paper: the acceleration u_d''(t)
// drives eq. (11)).
//   S(t) = sum_i a_i sin(omega_i t + phi_i), ramp r(t) = s^3 (10 - 15 s + 6 s^2), s = t/T_r
//   z_h = r S,  z_h' = r' S + r S',  a_h = z_h'' = r'' S + 2 r' S' + r S''   (m, m/s, m/s^2)
// Regular wave: one component a = heave_amp, omega = 2 pi/heave_T, phi = 0.
// JONSWAP: n_comp bins on [w_min, w_max], a_i = sqrt(2 S(omega_i) d_omega),
//   phi_i = 2 pi U_i with U_i from SplitMix64(seed).
// A vessel (vessel_rao.h) turns each wave component into heave: a_i <- |H(omega_i)| a_i,
//   phi_i <- phi_i + arg H(omega_i); vessel = none leaves the components as they are.
// Measured heave (heave_type = file, heave_record.h): S(t) is the file's interpolant.
// Live edits (GUI) cross-fade from the old to the new sea with the same C2 smootherstep over a
// blend time, so the prescribed heave stays C2 and x1, x2 stay exactly equal to z_h, z_h'.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "model/physics/params.h"

namespace heavelab {

struct HeaveSample {
    double z = 0;    // m
    double zd = 0;   // m/s
    double zdd = 0;  // m/s^2
};

struct WaveComponent {
    double amp = 0;    // m
    double omega = 0;  // rad/s
    double phase = 0;  // rad
};

// SplitMix64 generator (same seed, same numbers on every machine).
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
    std::uint64_t nextU64();
    double nextUniform();  // (z >> 11) * 2^-53, in [0, 1)
private:
    std::uint64_t state_;
};

// C2 smootherstep r(t/T) with derivatives; r = 0 for t <= 0, 1 for t >= T.
HeaveSample smootherstep(double t, double duration);

// The wave components of p's sea, through p's vessel RAO; empty for heave_type = file.
std::vector<WaveComponent> buildWaveComponents(const Params& p);
// Fraction of the sea's wave energy at frequencies outside p's RAO table (0 without a vessel or
// with a measured heave): the RAO is held at its end values there.
double energyOutsideRao(const Params& p);
// A one-line warning when more than 1 % of the energy lies outside the RAO table, else "".
std::string raoRangeWarning(const Params& p);
// JONSWAP (DNV form) heave spectrum S(omega), read as the vessel-heave spectrum, m^2 s/rad.
double jonswapSpectrum(double omega, double hs, double tp, double gamma);

class HeaveInput {
public:
    HeaveInput() = default;
    explicit HeaveInput(const Params& p);
    HeaveSample eval(double t) const;
    // Switch to the sea described by p, cross-fading over blendTime seconds from tStart.
    void blendTo(const Params& p, double tStart, double blendTime);
    const std::vector<WaveComponent>& components() const { return layers_.back().comps; }

private:
    // Sea states in the order they were set; layer i fades in over [start, start + duration).
    // S = S_0, then S = (1 - beta_i) S + beta_i S_i for each later layer: exact and C2 even when
    // an edit arrives while an earlier cross-fade is still running.
    struct Layer {
        std::vector<WaveComponent> comps;
        std::shared_ptr<const HeaveRecord> record;  // set for a measured heave (comps empty)
        double start = 0, duration = 0;
    };
    static HeaveSample evalLayer(const Layer& layer, double t);
    std::vector<Layer> layers_;
    double ramp_ = 0;
};

}  // namespace heavelab
