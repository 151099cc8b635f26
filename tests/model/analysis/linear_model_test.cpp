// Small-signal linear model and frequency response against independent expectations:
// closed-form static gains of the spring chain, the feed-forward chain's own poles, the design
// rule's notch of heave -> actuator rod end, and the mode table from the same A.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>

#include "model/physics/feedforward.h"
#include "model/analysis/frequency_response.h"
#include "model/analysis/linear_model.h"
#include "model/analysis/modal.h"
#include "model/physics/model_setup.h"
#include "model/io/scenario.h"
#include "model/physics/state.h"

using namespace heavelab;
using Cd = std::complex<double>;

namespace {

constexpr double kPi = std::numbers::pi;

Cd at(const LinearModel& m, const char* input, const char* output, double f) {
    const auto h = transferAt(m, m.inputIndex(input), f);
    return h[static_cast<std::size_t>(m.outputIndex(output))];
}

// 1 / sum(1/k): springs in series
double series(std::initializer_list<double> ks) {
    double s = 0;
    for (double k : ks) s += 1.0 / k;
    return 1.0 / s;
}

}  // namespace

TEST(LinearModel, StatesInputsOutputsFollowTheConfiguration) {
    const LinearModel a3 = buildLinearModel(presetById("A3").params);
    // x3..x14 and z1, z2: heave is the input, the sub states are frozen
    EXPECT_EQ(a3.states.size(), 14u);
    EXPECT_EQ(a3.stateIndex(kX1HeavePos), -1);
    EXPECT_EQ(a3.stateIndex(kX2HeaveVel), -1);
    EXPECT_EQ(a3.stateIndex(kX15SubPos), -1);
    EXPECT_EQ(a3.A.rows(), 14);
    EXPECT_EQ(a3.inputs.size(), 2u);
    EXPECT_EQ(a3.inputs[0].name, "heave");
    EXPECT_EQ(a3.inputs[1].name, "seal_force");
    for (const char* o : {"bit_load", "rope_load", "stroke", "hook_load", "rod_end", "act_force"})
        EXPECT_GE(a3.outputIndex(o), 0) << o;
    EXPECT_EQ(a3.outputIndex("sub_force"), -1);

    const LinearModel i1 = buildLinearModel(presetById("I1").params);
    EXPECT_EQ(i1.states.size(), 16u);
    EXPECT_GE(i1.outputIndex("sub_force"), 0);

    const LinearModel p0 = buildLinearModel(presetById("P0").params);
    EXPECT_EQ(p0.states.size(), 8u);  // x7..x14: actuator and delay bypassed
    EXPECT_EQ(p0.outputIndex("rod_end"), -1);

    Params noDelay = presetById("A3").params;
    noDelay.set(P::tau_d, 0.0);
    EXPECT_EQ(buildLinearModel(noDelay).states.size(), 12u);
}

// The outputs come from the signal table, in the order `freq` prints them; each names its
// signal-table row (rod_end is the linear model's own).
TEST(LinearModel, OutputsAreTheSignalTableRowsInFreqOrder) {
    auto names = [](const LinearModel& m) {
        std::vector<std::string> v;
        for (const Channel& c : m.outputs) v.push_back(c.name);
        return v;
    };
    const LinearModel i1 = buildLinearModel(presetById("I1").params);
    EXPECT_EQ(names(i1), (std::vector<std::string>{"bit_load", "rope_load", "stroke", "hook_load",
                                                   "lower_tension", "bit_pos", "rod_end",
                                                   "act_force", "sub_force"}));
    EXPECT_EQ(names(buildLinearModel(presetById("P0").params)),
              (std::vector<std::string>{"bit_load", "rope_load", "stroke", "hook_load",
                                        "lower_tension", "bit_pos"}));
    for (std::size_t o = 0; o < i1.outputs.size(); ++o) {
        const Channel& c = i1.outputs[o];
        if (c.name == "rod_end") {
            EXPECT_FALSE(c.signal.has_value());
            continue;
        }
        ASSERT_TRUE(c.signal.has_value()) << c.name;
        EXPECT_EQ(signalSpec(*c.signal).key, c.name);
        EXPECT_EQ(signalSpec(*c.signal).unit, c.unit);
        EXPECT_EQ(i1.outputIndex(*c.signal), static_cast<int>(o));
    }
    EXPECT_EQ(i1.outputIndex(Sig::air_force), -1);
}

// At (almost) zero frequency the washout has switched the feed-forward off, so the vessel pulls
// on the string through the ground springs of the compensator (k_h + k_air) in series with the
// rope, the two sections and the formation (and the sub): F_c = -k_series * heave.
TEST(LinearModel, StaticHeaveGainIsTheSeriesSpringChain) {
    for (const char* id : {"A3", "I1", "P0", "A4"}) {
        const Params p = presetById(id).params;
        const ModelConstants c = buildModelConstants(p);
        const LinearModel m = buildLinearModel(p);
        const double kGround = (c.active ? c.kh : 0.0) + c.bal.kAir;
        const double kSeries = c.sub ? series({kGround, c.k2, c.depth.k3, c.depth.k4, c.kbs, c.k6})
                                     : series({kGround, c.k2, c.depth.k3, c.depth.k4, c.k6});
        const Cd h = at(m, "heave", "bit_load", 1e-7);
        EXPECT_NEAR(h.real(), -kSeries, 1e-5 * kSeries) << id;
        EXPECT_NEAR(std::abs(h.imag()), 0.0, 1e-4 * kSeries) << id;
        // the ground springs stretch by F/k_ground: stroke x7 - x1 = -(k_series/k_ground) x1
        EXPECT_NEAR(at(m, "heave", "stroke", 1e-7).real(), -kSeries / kGround, 1e-6) << id;
    }
}

// A static force on m1 splits between the compensator's ground springs and the chain below it.
TEST(LinearModel, StaticSealForceGainSplitsBetweenGroundAndString) {
    for (const char* id : {"A3", "I1", "P0"}) {
        const Params p = presetById(id).params;
        const ModelConstants c = buildModelConstants(p);
        const LinearModel m = buildLinearModel(p);
        const double kGround = (c.active ? c.kh : 0.0) + c.bal.kAir;
        const double kBelow = c.sub ? series({c.k2, c.depth.k3, c.depth.k4, c.kbs, c.k6})
                                    : series({c.k2, c.depth.k3, c.depth.k4, c.k6});
        const double x7 = 1.0 / (kGround + kBelow);
        const Cd bit = at(m, "seal_force", "bit_load", 1e-9);
        EXPECT_NEAR(bit.real(), -kBelow * x7, 1e-6 * kBelow * x7) << id;
        EXPECT_NEAR(at(m, "seal_force", "rope_load", 1e-9).real(), kBelow * x7, 1e-6) << id;
        EXPECT_NEAR(at(m, "seal_force", "stroke", 1e-9).real(), x7, 1e-6 * x7) << id;
    }
}

// The feed-forward chain does not see the mechanics, so A is block triangular and its poles
// are the documented ones: swash -50 and -1/60, Pade -42.86 +- 24.74j at 70 ms, and the pump
// s^2 + c_eq s + kp2 with the describing-function damping c_eq of the design rule.
TEST(LinearModel, FeedForwardPolesAreTheChainsOwn) {
    const Params p = presetById("A3").params;
    const LinearModel m = buildLinearModel(p);
    const double wd = 2 * kPi / 10.0;
    EXPECT_NEAR(m.pumpDamping, 8.0 / (3 * kPi) * 25.0 * 0.6 * wd, 1e-12);
    const Eigen::VectorXcd ev = m.A.eigenvalues();
    const Cd pumpPole =
        (-m.pumpDamping + Cd(0, 1) * std::sqrt(4 * 625.0 - std::pow(m.pumpDamping, 2))) / 2.0;
    for (const Cd want : {Cd(-50.0, 0.0), Cd(-1.0 / 60.0, 0.0), Cd(-42.857, 24.744),
                          Cd(-42.857, -24.744), pumpPole, std::conj(pumpPole)}) {
        double best = 1e9;
        for (Eigen::Index i = 0; i < ev.size(); ++i) best = std::min(best, std::abs(ev(i) - want));
        EXPECT_LT(best, 2e-3 * std::max(1.0, std::abs(want))) << want;
    }
}

// The mode table from the same matrices: the eigenvalues of the whole A (the small-signal linearisation) are
// the mechanical modes of calcModes plus the feed-forward poles, and calcModes still gives 15.4.
TEST(LinearModel, ModalTableComesFromTheSameA) {
    const Params p = presetById("I1").params;
    const LinearModel m = buildLinearModel(p, modalLinearisation());
    const ModalResult modes = calcModes(p);
    const std::vector<double> spec{0.387, 1.155, 1.923, 4.319, 8.753};
    ASSERT_EQ(modes.modes.size(), spec.size());
    const Eigen::VectorXcd ev = m.A.eigenvalues();
    for (std::size_t k = 0; k < spec.size(); ++k) {
        EXPECT_NEAR(modes.modes[k].freqHz, spec[k], 0.0006);
        bool found = false;
        for (Eigen::Index i = 0; i < ev.size(); ++i)
            found = found || (ev(i).imag() > 0 &&
                              std::abs(std::abs(ev(i)) / (2 * kPi) - modes.modes[k].freqHz) < 1e-9);
        EXPECT_TRUE(found) << "mode " << k << " is not an eigenvalue of the full A";
    }
    // the describing-function model is the default: more seal damping than the literal
    const LinearModel df = buildLinearModel(p);
    EXPECT_NEAR(df.sealDamping, 25000.0 + 4 * 15000.0 / (kPi * 2 * kPi / 10 * 0.6), 1e-6);
    EXPECT_NEAR(df.dollyDamping, 4 * 1000.0 / (kPi * 2 * kPi / 10 * 0.6), 1e-9);
    EXPECT_EQ(m.sealDamping, 25000.0);
    EXPECT_EQ(m.dollyDamping, 0.0);
}

// The design rule makes the linearised chain x1 -> x5 exactly -1 at 1/heave_T, so the rod
// end x1 + x5 stands still in space there.
TEST(FeedForwardNotch, RodEndVanishesAtTheDesignFrequency) {
    // defaults: ks2, ks3 are the design values printed to 10 digits
    {
        const LinearModel m = buildLinearModel(presetById("A3").params);
        EXPECT_LT(std::abs(at(m, "heave", "rod_end", 0.1)), 1e-9);
        EXPECT_GT(std::abs(at(m, "heave", "rod_end", 0.09)), 1e-3);  // it is a notch, not zero
        EXPECT_GT(std::abs(at(m, "heave", "rod_end", 0.11)), 1e-3);
    }
    // retuned for other seas and delays: the notch follows, to rounding
    struct Case {
        double T, tau, amp;
    };
    for (const Case cs :
         {Case{10, 0.07, 0.6}, Case{15, 0.09, 1.0}, Case{6, 0.0, 0.3}, Case{25, 0.15, 2.0}}) {
        Params p = presetById("I1").params;
        p.set(P::heave_T, cs.T);
        p.set(P::tau_d, cs.tau);
        p.set(P::heave_amp, cs.amp);
        p.set(P::ff_autotune, 1);
        const LinearModel m = buildLinearModel(p);
        const double h = std::abs(at(m, "heave", "rod_end", 1.0 / cs.T));
        EXPECT_LT(h, 1e-13) << "T " << cs.T << " tau " << cs.tau;
    }
}

// Heave -> bit load has its minimum near 1/heave_T; the air-spring (k_air, c1), seal and dolly
// paths that bypass the actuator shift it a little (measured: -6.5 % for A1/A3/I1/A4 at 10 s,
// -4.2 % for A3 retuned to 15 s, -9.5 % for I2 retuned to 6 s).
TEST(FeedForwardNotch, BitLoadMinimumIsWithinTenPercentOfTheDesignFrequency) {
    struct Case {
        const char* id;
        double T;
        bool retune;
    };
    for (const Case cs : {Case{"A3", 10, false}, Case{"A1", 10, false}, Case{"I1", 10, false},
                          Case{"A4", 10, false}, Case{"A3", 15, true}, Case{"I2", 6, true}}) {
        Params p = presetById(cs.id).params;
        p.set(P::heave_T, cs.T);
        if (cs.retune) p.set(P::ff_autotune, 1);
        const LinearModel m = buildLinearModel(p);
        const double fd = 1.0 / cs.T;
        const auto grid = logFrequencyGrid(fd / 3, fd * 3, 4001);
        const FrequencyResponse r = frequencyResponse(m, "heave", grid);
        const auto& mag = r.find("bit_load")->mag;
        const auto k =
            static_cast<std::size_t>(std::min_element(mag.begin(), mag.end()) - mag.begin());
        EXPECT_LT(std::abs(grid[k] - fd) / fd, 0.10)
            << cs.id << " T " << cs.T << ": minimum at " << grid[k] << " Hz";
        // and it is a real dip: the response an octave away is several times larger
        EXPECT_GT(std::abs(at(m, "heave", "bit_load", 2 * fd)), 3 * mag[k]) << cs.id;
    }
}

TEST(FrequencyResponse, PhaseIsInTheHalfOpenInterval) {
    EXPECT_EQ(phaseDegrees(Cd(-1.0, 0.0)), 180.0);
    EXPECT_EQ(phaseDegrees(Cd(-1.0, -0.0)), 180.0);  // arg = -pi maps to +180
    EXPECT_EQ(phaseDegrees(Cd(0.0, 0.0)), 0.0);
    EXPECT_NEAR(phaseDegrees(Cd(0.0, -2.0)), -90.0, 1e-12);
    const LinearModel m = buildLinearModel(presetById("I1").params);
    const auto f = logFrequencyGrid(kDefaultFreqMinHz, kDefaultFreqMaxHz, kDefaultFreqCount);
    for (const char* in : {"heave", "seal_force"}) {
        const FrequencyResponse r = frequencyResponse(m, in, f);
        ASSERT_EQ(r.outputs.size(), m.outputs.size());
        for (const auto& o : r.outputs)
            for (std::size_t k = 0; k < f.size(); ++k) {
                EXPECT_GT(o.phaseDeg[k], -180.0);
                EXPECT_LE(o.phaseDeg[k], 180.0);
                EXPECT_DOUBLE_EQ(o.mag[k], std::abs(o.h[k]));
            }
    }
}

TEST(FrequencyResponse, LogGridAndErrors) {
    const auto f = logFrequencyGrid(0.02, 20, 400);
    ASSERT_EQ(f.size(), 400u);
    EXPECT_EQ(f.front(), 0.02);
    EXPECT_EQ(f.back(), 20.0);
    EXPECT_NEAR(f[1] / f[0], std::pow(1000.0, 1.0 / 399), 1e-12);
    const LinearModel m = buildLinearModel(presetById("A3").params);
    const std::vector<double> bad{0.1, -1.0};
    EXPECT_THROW(frequencyResponse(m, "heave", bad), std::invalid_argument);
    const std::vector<double> ok{0.1};
    EXPECT_THROW(frequencyResponse(m, "wind", ok), std::invalid_argument);
    // the describing function needs an amplitude when there is Coulomb friction to linearise
    Params p = presetById("A3").params;
    p.set(P::heave_amp, 0.0);
    EXPECT_THROW(buildLinearModel(p), std::invalid_argument);
    EXPECT_NO_THROW(buildLinearModel(p, modalLinearisation()));
    p.set(P::F1, 0.0);
    p.set(P::F3, 0.0);
    EXPECT_NO_THROW(buildLinearModel(p));
}

// The sub isolates the bit from the string's 1.9 / 4.3 Hz content (paper Sec. 7): per newton of
// seal force and per metre of heave, I1 passes far less to the bit there than A3.
TEST(FrequencyResponse, SubAttenuatesTheRingingModesAtTheBit) {
    const LinearModel a3 = buildLinearModel(presetById("A3").params);
    const LinearModel i1 = buildLinearModel(presetById("I1").params);
    for (double f : {1.9, 4.3}) {
        for (const char* in : {"heave", "seal_force"}) {
            const double ha = std::abs(at(a3, in, "bit_load", f));
            const double hi = std::abs(at(i1, in, "bit_load", f));
            EXPECT_LT(hi, 0.2 * ha) << in << " at " << f << " Hz";
        }
        // ... while the rope still rings (the sub isolates the bit, not the rope)
        const double ra = std::abs(at(a3, "seal_force", "rope_load", f));
        const double ri = std::abs(at(i1, "seal_force", "rope_load", f));
        EXPECT_GT(ri, 0.5 * ra) << f;
    }
}
