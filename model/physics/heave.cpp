// Vessel heave input (regular wave, JONSWAP sea, through a vessel RAO, measured heave,
// cross-fades); equations in heave.h.
#include "model/physics/heave.h"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "model/physics/heave_record.h"
#include "model/physics/vessel_rao.h"

namespace heavelab {

std::uint64_t SplitMix64::nextU64() {
    state_ += 0x9E3779B97F4A7C15ULL;
    std::uint64_t z = state_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

double SplitMix64::nextUniform() {
    return static_cast<double>(nextU64() >> 11) * 0x1.0p-53;
}

HeaveSample smootherstep(double t, double duration) {
    if (duration <= 0.0 || t >= duration) return {1.0, 0.0, 0.0};
    if (t <= 0.0) return {0.0, 0.0, 0.0};
    const double s = t / duration;
    HeaveSample r;
    r.z = s * s * s * (10.0 - 15.0 * s + 6.0 * s * s);
    r.zd = 30.0 * s * s * (1.0 - s) * (1.0 - s) / duration;
    r.zdd = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s) / (duration * duration);
    return r;
}

double jonswapSpectrum(double omega, double hs, double tp, double gamma) {
    const double wp = 2.0 * std::numbers::pi / tp;
    const double sigma = omega <= wp ? 0.07 : 0.09;
    const double ag = 1.0 - 0.287 * std::log(gamma);
    const double pm = 5.0 / 16.0 * hs * hs * std::pow(wp, 4) * std::pow(omega, -5) *
                      std::exp(-1.25 * std::pow(omega / wp, -4));
    const double peak =
        std::pow(gamma, std::exp(-(omega - wp) * (omega - wp) / (2.0 * sigma * sigma * wp * wp)));
    return ag * pm * peak;
}

namespace {

// a_i <- |H| a_i, phi_i <- phi_i + arg H; without a vessel the components stay bit for bit
void throughVessel(const Params& p, std::vector<WaveComponent>& comps) {
    const VesselRao* rao = p.vesselRao();
    if (rao == nullptr) return;
    for (auto& c : comps) {
        const RaoValue h = raoAt(*rao, c.omega);
        c.amp *= h.amp;
        c.phase += h.phase;
    }
}

std::vector<WaveComponent> waveComponents(const Params& p) {
    std::vector<WaveComponent> comps;
    if (p.heaveType() == HeaveType::kFile) return comps;
    if (p.heaveType() == HeaveType::kRegular) {
        comps.push_back({p[P::heave_amp], 2.0 * std::numbers::pi / p[P::heave_T], 0.0});
        return comps;
    }
    const int n = static_cast<int>(p[P::n_comp]);
    const double wmin = p[P::w_min];
    const double dw = (p[P::w_max] - wmin) / n;
    SplitMix64 rng(static_cast<std::uint64_t>(p[P::seed]));
    comps.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const double w = wmin + (i + 0.5) * dw;
        const double a = std::sqrt(2.0 * jonswapSpectrum(w, p[P::Hs], p[P::Tp], p[P::gamma]) * dw);
        comps.push_back({a, w, 2.0 * std::numbers::pi * rng.nextUniform()});
    }
    return comps;
}

}  // namespace

std::vector<WaveComponent> buildWaveComponents(const Params& p) {
    std::vector<WaveComponent> comps = waveComponents(p);
    throughVessel(p, comps);
    return comps;
}

double energyOutsideRao(const Params& p) {
    const VesselRao* rao = p.vesselRao();
    if (rao == nullptr || p.heaveType() == HeaveType::kFile) return 0.0;
    const double lo = rao->omega.front(), hi = rao->omega.back();
    double total = 0.0, outside = 0.0;
    for (const auto& c : waveComponents(p)) {
        const double e = c.amp * c.amp;
        total += e;
        if (c.omega < lo || c.omega > hi) outside += e;
    }
    return total > 0.0 ? outside / total : 0.0;
}

std::string raoRangeWarning(const Params& p) {
    const double f = energyOutsideRao(p);
    if (!(f > 0.01)) return "";
    const VesselRao& rao = *p.vesselRao();
    char text[160];
    std::snprintf(text, sizeof text,
                  "%.3g %% of the sea's wave energy lies outside the vessel RAO's periods "
                  "%.3g-%.3g s; the RAO's end values are held there",
                  100.0 * f, 2.0 * std::numbers::pi / rao.omega.back(),
                  2.0 * std::numbers::pi / rao.omega.front());
    return text;
}

namespace {
std::shared_ptr<const HeaveRecord> recordOf(const Params& p) {
    return p.heaveType() == HeaveType::kFile ? p.heaveRecord() : nullptr;
}
}  // namespace

HeaveInput::HeaveInput(const Params& p) : ramp_(p[P::heave_ramp]) {
    layers_.push_back({buildWaveComponents(p), recordOf(p), 0.0, 0.0});
}

HeaveSample HeaveInput::evalLayer(const Layer& layer, double t) {
    if (layer.record) return heaveRecordAt(*layer.record, t);
    HeaveSample s;
    for (const auto& c : layer.comps) {
        const double arg = c.omega * t + c.phase;
        const double sn = std::sin(arg);
        const double cs = std::cos(arg);
        s.z += c.amp * sn;
        s.zd += c.amp * c.omega * cs;
        s.zdd -= c.amp * c.omega * c.omega * sn;
    }
    return s;
}

HeaveSample HeaveInput::eval(double t) const {
    HeaveSample sum = evalLayer(layers_.front(), t);
    for (std::size_t i = 1; i < layers_.size(); ++i) {
        // cross-fade S = (1 - beta) S_old + beta S_new with a C2 beta(t)
        const HeaveSample b = smootherstep(t - layers_[i].start, layers_[i].duration);
        if (b.z == 0.0 && b.zd == 0.0 && b.zdd == 0.0) continue;
        const HeaveSample nw = evalLayer(layers_[i], t);
        const double dz = nw.z - sum.z, dzd = nw.zd - sum.zd, dzdd = nw.zdd - sum.zdd;
        sum = {sum.z + b.z * dz, sum.zd + b.zd * dz + b.z * dzd,
               sum.zdd + b.zdd * dz + 2.0 * b.zd * dzd + b.z * dzdd};
    }
    // ramp-in: z_h = r S, z_h' = r' S + r S', z_h'' = r'' S + 2 r' S' + r S''
    const HeaveSample r = smootherstep(t, ramp_);
    return {r.z * sum.z, r.zd * sum.z + r.z * sum.zd,
            r.zdd * sum.z + 2.0 * r.zd * sum.zd + r.z * sum.zdd};
}

void HeaveInput::blendTo(const Params& p, double tStart, double blendTime) {
    // layers fully faded out before tStart no longer contribute: drop them
    std::size_t firstLive = 0;
    for (std::size_t i = 1; i < layers_.size(); ++i)
        if (tStart >= layers_[i].start + layers_[i].duration) firstLive = i;
    layers_.erase(layers_.begin(), layers_.begin() + static_cast<long>(firstLive));
    layers_.push_back({buildWaveComponents(p), recordOf(p), tStart, blendTime});
    // the ramp-in belongs to the run's start (set at reset); changing it mid-run would break C2
}

}  // namespace heavelab
