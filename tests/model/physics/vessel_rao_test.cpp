// The vessel between the waves and the heave: the RAO table reader (header kinds, sorting, phase
// unwrapping, refusals naming the line), the built-in vessels against their closed form, the
// wave components through the RAO, the heave variance of a JONSWAP sea through a vessel against
// int S |H|^2 d omega, and the spectrum feed-forward design over S |H|^2.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/io/scenario.h"
#include "model/physics/feedforward.h"
#include "model/physics/heave.h"
#include "model/physics/model_setup.h"
#include "model/physics/vessel_rao.h"
#include "model/run/simulation.h"
#include "tests/model/test_files.h"

using namespace heavelab;

namespace {

constexpr double kPi = std::numbers::pi;

using test::writeTemp;

std::string refusal(const std::string& text) {
    return test::refusalOf([&] { parseVesselRao(text, "rao.csv"); });
}

struct Collect : SampleSink {
    std::vector<Sample> samples;
    void onSample(const Sample& s) override { samples.push_back(s); }
};

Collect run(const Params& p, double tEnd) {
    Simulation sim(p);
    Collect c;
    sim.advanceTo(tEnd, c);
    return c;
}

// The closed form the shipped tables come from (tools/vessel_rao_tables.py), written out again.
std::complex<double> oneDofRao(double period, double aw, double m, double a, double d,
                               double zeta) {
    const double w = 2 * kPi / period, c = 1025.0 * 9.81 * aw, mt = m + a;
    const double b = 2 * zeta * std::sqrt(c * mt);
    return c * std::exp(-w * w / 9.81 * d) / std::complex<double>(c - mt * w * w, b * w);
}

}  // namespace

TEST(VesselRao, PeriodHertzAndRadianTablesGiveTheSameRaoSortedAndUnwrapped) {
    // rows out of order; the phase crosses +-180 deg between 0.5 and 0.6 rad/s
    const VesselRao byT = parseVesselRao(
        "# a comment\nperiod_s,amplitude_m_per_m,phase_deg\n" + std::to_string(2 * kPi / 0.6) +
            ",0.5,-170\n" + std::to_string(2 * kPi / 0.4) + ",1.0,100\n" +
            std::to_string(2 * kPi / 0.5) + ",0.8,170\n",
        "t.csv");
    const VesselRao byHz = parseVesselRao("frequency_hz,amplitude_m_per_m,phase_deg\n" +
                                              std::to_string(0.5 / (2 * kPi)) + ",0.8,170\n" +
                                              std::to_string(0.4 / (2 * kPi)) + ",1.0,100\n" +
                                              std::to_string(0.6 / (2 * kPi)) + ",0.5,-170\n",
                                          "f.csv");
    const VesselRao byRad = parseVesselRao(
        "frequency_rad_s,amplitude_m_per_m,phase_deg\n0.4,1.0,100\n0.6,0.5,-170\n0.5,0.8,170\n",
        "w.csv");
    for (const VesselRao* r : {&byT, &byHz, &byRad}) {
        ASSERT_EQ(r->omega.size(), 3u);
        EXPECT_NEAR(r->omega[0], 0.4, 1e-6);
        EXPECT_NEAR(r->omega[2], 0.6, 1e-6);
        EXPECT_NEAR(r->phase[2] * 180 / kPi, 190.0, 1e-9);  // -170 unwrapped after 170
        // halfway between 0.5 and 0.6 rad/s: amplitude 0.65, phase 180 deg (not 0)
        const RaoValue h = raoAt(*r, 0.55);
        EXPECT_NEAR(h.amp, 0.65, 1e-5);
        EXPECT_NEAR(h.phase * 180 / kPi, 180.0, 1e-3);
        // outside the table the end rows are held
        EXPECT_EQ(raoAt(*r, 0.1).amp, 1.0);
        EXPECT_EQ(raoAt(*r, 3.0).amp, 0.5);
    }
}

TEST(VesselRao, RefusalsNameTheLine) {
    const std::string h = "period_s,amplitude_m_per_m,phase_deg\n";
    EXPECT_EQ(refusal(h + "10,1,0\n12,1,0\n"), "rao.csv: 2 rows; a RAO table needs at least 3");
    EXPECT_EQ(refusal(h + "10,1,0\n12,1,0\n10,0.5,0\n"),
              "rao.csv: line 4: period_s repeats the one of line 2");
    EXPECT_EQ(refusal(h + "10,1,0\n12,-1,0\n14,1,0\n"),
              "rao.csv: line 3: amplitude_m_per_m must not be negative");
    EXPECT_EQ(refusal(h + "10,1,0\n12,abc,0\n14,1,0\n"),
              "rao.csv: line 3: amplitude_m_per_m = 'abc' is not a finite number");
    EXPECT_EQ(refusal(h + "10,1,0\n12,nan,0\n14,1,0\n"),
              "rao.csv: line 3: amplitude_m_per_m = 'nan' is not a finite number");
    EXPECT_EQ(refusal(h + "10,1,0\n0,1,0\n14,1,0\n"),
              "rao.csv: line 3: period_s must be greater than 0");
    EXPECT_EQ(refusal(h + "10,1\n12,1,0\n14,1,0\n"), "rao.csv: line 2: 2 cells, the header has 3");
    EXPECT_NE(refusal("period,amp,phase\n10,1,0\n12,1,0\n14,1,0\n").find("the header must be"),
              std::string::npos);
}

TEST(VesselRao, BuiltInVesselsAreTheirDocumentedClosedForm) {
    const VesselRao& semi = builtInVessel("semisub");
    const VesselRao& ship = builtInVessel("drillship");
    for (double t : {4.0, 8.0, 10.0, 15.5, 21.0, 30.0, 40.0}) {
        const auto hs = oneDofRao(t, 576, 4.0e7, 2.4e7, 20, 0.2);
        const auto hd = oneDofRao(t, 7500, 1.0e8, 1.0e8, 18, 0.35);
        const RaoValue s = raoAt(semi, 2 * kPi / t), d = raoAt(ship, 2 * kPi / t);
        EXPECT_NEAR(s.amp, std::abs(hs), 1e-6) << t;
        EXPECT_NEAR(s.phase, std::arg(hs), 1e-6) << t;
        EXPECT_NEAR(d.amp, std::abs(hd), 1e-6) << t;
        EXPECT_NEAR(d.phase, std::arg(hd), 1e-6) << t;
    }
    // the figures in the tables' headers: natural periods 20.9 s and 10.2 s (phase -90 deg),
    // long waves are followed (|H| -> 1), short ones filtered out
    EXPECT_NEAR(raoAt(semi, 2 * kPi / 20.89).phase * 180 / kPi, -90.0, 1.0);
    EXPECT_NEAR(raoAt(ship, 2 * kPi / 10.23).phase * 180 / kPi, -90.0, 1.0);
    EXPECT_NEAR(raoAt(semi, 2 * kPi / 20.89).amp, 2.079, 0.01);
    EXPECT_NEAR(raoAt(ship, 2 * kPi / 40.0).amp, 1.004, 0.001);
    EXPECT_LT(raoAt(semi, 2 * kPi / 10.0).amp, 0.14);
    EXPECT_THROW(builtInVessel("barge"), std::invalid_argument);
}

TEST(VesselRao, UnitRaoWithZeroPhaseGivesTheRunWithoutAVesselBitForBit) {
    const std::string path = writeTemp(
        "unit_rao.csv", "period_s,amplitude_m_per_m,phase_deg\n3,1,0\n10,1,0\n40,1,0\n");
    for (const char* id : {"A3", "J1"}) {
        const Params p = presetById(id).params;
        Params q = p;
        q.setFromString("vessel", "file");
        q.setFromString("vessel_rao", path);
        q.validate();
        const Collect a = run(p, 20.0), b = run(q, 20.0);
        ASSERT_EQ(a.samples.size(), b.samples.size());
        for (std::size_t i = 0; i < a.samples.size(); ++i)
            ASSERT_EQ(a.samples[i].x, b.samples[i].x) << id << " sample " << i;
    }
}

TEST(VesselRao, RegularWaveThroughATableIsTheWaveWithAmplitudeAndPhaseSetByHand) {
    // rows around 9 s in any order: |H| and the phase are interpolated linearly in omega
    const std::string path =
        writeTemp("rao_9s.csv",
                  "period_s,amplitude_m_per_m,phase_deg\n10,0.4,-60\n8,0.8,-20\n12,0.2,-100\n");
    Params p = presetById("A1").params;
    p.set(P::heave_T, 9.0);
    Params q = p;
    q.setFromString("vessel", "file");
    q.setFromString("vessel_rao", path);
    const double w = 2 * kPi / 9.0, w8 = 2 * kPi / 8.0, w10 = 2 * kPi / 10.0;
    const double s = (w - w10) / (w8 - w10);
    const double amp = 0.4 + (0.8 - 0.4) * s, phase = (-60 + (-20 + 60) * s) * kPi / 180;
    const HeaveInput h(q);
    for (double t : {40.0, 47.3, 123.4}) {  // after the ramp-in
        EXPECT_NEAR(h.eval(t).z, amp * p[P::heave_amp] * std::sin(w * t + phase), 1e-12);
        EXPECT_NEAR(h.eval(t).zdd, -w * w * amp * p[P::heave_amp] * std::sin(w * t + phase), 1e-12);
    }
    // with the phase zero at the wave period the run is the wave of amplitude |H| heave_amp
    const std::string flat = writeTemp(
        "rao_flat.csv", "period_s,amplitude_m_per_m,phase_deg\n8,0.5,0\n9,0.5,0\n12,0.5,0\n");
    Params r = p;
    r.setFromString("vessel", "file");
    r.setFromString("vessel_rao", flat);
    Params byHand = p;
    byHand.set(P::heave_amp, 0.5 * p[P::heave_amp]);
    const Collect a = run(r, 20.0), b = run(byHand, 20.0);
    ASSERT_EQ(a.samples.size(), b.samples.size());
    for (std::size_t i = 0; i < a.samples.size(); ++i) ASSERT_EQ(a.samples[i].x, b.samples[i].x);
}

// A long irregular sea through each built-in vessel, heave only: the time variance of the heave
// is the heave spectrum's area int S(omega) |H(omega)|^2 d omega (Simpson, 20 000 intervals).
TEST(VesselRao, JonswapHeaveVarianceIsTheAreaOfSTimesRaoSquared) {
    for (const char* vessel : {"semisub", "drillship"}) {
        Params p = presetById("J1").params;
        p.setFromString("vessel", vessel);
        p.set(P::heave_ramp, 0.0);
        p.set(P::Tp, 12.0);
        p.set(P::Hs, 4.0);
        const HeaveInput h(p);
        const double dt = 0.5, span = 4.0 * 3600.0;
        double sum = 0, sum2 = 0;
        int n = 0;
        for (double t = 0; t < span; t += dt, ++n) {
            const double z = h.eval(t).z;
            sum += z;
            sum2 += z * z;
        }
        const double variance = sum2 / n - (sum / n) * (sum / n);
        const int m = 20000;
        const double a = p[P::w_min], b = p[P::w_max], dw = (b - a) / m;
        const VesselRao& rao = builtInVessel(vessel);
        double area = 0;
        for (int i = 0; i <= m; ++i) {
            const double w = a + i * dw;
            const double hh = raoAt(rao, w).amp;
            const double f = jonswapSpectrum(w, p[P::Hs], p[P::Tp], p[P::gamma]) * hh * hh;
            area += f * (i == 0 || i == m ? 1 : i % 2 == 1 ? 4 : 2);
        }
        area *= dw / 3;
        EXPECT_NEAR(variance / area, 1.0, 0.03) << vessel;
        RecordProperty(std::string(vessel) + "_variance_ratio", std::to_string(variance / area));
    }
}

TEST(VesselRao, SpectrumFeedForwardWeighsTheHeaveSpectrum) {
    Params p = presetById("J1").params;
    p.setFromString("ff_design", "spectrum");
    p.setFromString("vessel", "semisub");
    // the samples by hand: S(omega_i) |H(omega_i)|^2 d omega
    Params bare = p;
    bare.setFromString("vessel", "none");
    SpectrumSamples s = jonswapSamples(bare);
    for (std::size_t i = 0; i < s.omega.size(); ++i) {
        const double hh = raoAt(builtInVessel("semisub"), s.omega[i]).amp;
        s.weight[i] *= hh * hh;
    }
    const FeedForwardGains byHand = designFeedForwardOver(p, s, spectrumPumpDamping(p, s));
    const FeedForwardGains g = designFeedForward(p);
    EXPECT_DOUBLE_EQ(g.ks2, byHand.ks2);
    EXPECT_DOUBLE_EQ(g.ks3, byHand.ks3);
    const FeedForwardGains noVessel = designFeedForward(bare);
    EXPECT_GT(std::abs(g.ks3 - noVessel.ks3), 1e-6);  // the semisub's heave is slower: other gains
}

TEST(VesselRao, RangeWarningAboveOnePercentOfTheEnergyOutsideTheTable) {
    const std::string path = writeTemp(
        "rao_narrow.csv", "period_s,amplitude_m_per_m,phase_deg\n8,1,0\n10,1,0\n12,1,0\n");
    Params p = presetById("J1").params;
    p.setFromString("vessel", "file");
    p.setFromString("vessel_rao", path);
    EXPECT_GT(energyOutsideRao(p), 0.01);
    EXPECT_NE(raoRangeWarning(p).find("outside the vessel RAO's periods 8-12 s"), std::string::npos)
        << raoRangeWarning(p);
    p.setFromString("vessel", "semisub");  // 3-40 s covers the band 0.25-2 rad/s
    EXPECT_EQ(energyOutsideRao(p), 0.0);
    EXPECT_EQ(raoRangeWarning(p), "");
}

TEST(VesselRao, FileVesselNeedsItsTable) {
    Params p;
    p.setFromString("vessel", "file");
    const std::string why = test::refusalOf([&] { p.validate(); }, "no error");
    EXPECT_NE(why.find("needs 'vessel_rao'"), std::string::npos) << why;
    EXPECT_THROW(p.setFromString("vessel_rao", ::testing::TempDir() + "no_such.csv"),
                 std::invalid_argument);
}

TEST(VesselRao, LinearSealDampingUsesTheVesselsHeaveAmplitude) {
    const std::string flat = writeTemp(
        "rao_half.csv", "period_s,amplitude_m_per_m,phase_deg\n5,0.5,0\n10,0.5,-30\n20,0.5,-60\n");
    Params p = presetById("A1").params;
    p.set(P::linear_seal, 1.0);
    Params q = p;
    q.setFromString("vessel", "file");
    q.setFromString("vessel_rao", flat);
    Params byHand = p;
    byHand.set(P::heave_amp, 0.5 * p[P::heave_amp]);
    EXPECT_DOUBLE_EQ(buildModelConstants(q).c1, buildModelConstants(byHand).c1);
    EXPECT_GT(buildModelConstants(q).c1, buildModelConstants(p).c1);
}
