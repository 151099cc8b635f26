// Spectrum-weighted feed-forward design: optimality against an independent evaluation
// of J through the small-signal model's rod-end response, the narrow-band limit, the ff_design key
// in scenario files, and the J1 run with both designs.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include "model/physics/feedforward.h"
#include "model/analysis/frequency_response.h"
#include "model/physics/heave.h"
#include "model/analysis/linear_model.h"
#include "model/analysis/metrics.h"
#include "model/physics/model_setup.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {

Params jonswapParams(double hs, double tp, double gamma, double tau) {
    Params p = presetById("J1").params;
    p.set(P::Hs, hs);
    p.set(P::Tp, tp);
    p.set(P::gamma, gamma);
    p.set(P::tau_d, tau);
    // the single-frequency design's natural reading of this sea: period Tp, amplitude Hs/2
    p.set(P::heave_T, tp);
    p.set(P::heave_amp, hs / 2.0);
    return p;
}

// J = int S |rod_end/heave|^2 d omega, evaluated independently of feedforward.cpp: the rod end
// (x1 + x5) of buildLinearModel's frequency response, JONSWAP from heave.h, trapezoid rule on a
// grid of its own. The linear model's pump damping is set to the design's statistical c_eq
// through its describing-function operating point (c_eq = 8/(3 pi) frp X w_d).
double independentJ(Params p, const FeedForwardGains& g, double ceq) {
    p.set(P::ff_autotune, 0);
    p.set(P::ks2, g.ks2);
    p.set(P::ks3, g.ks3);
    LinearOptions o;
    o.omegaD = 2.0 * std::numbers::pi / p[P::Tp];
    o.amplitude = ceq * 3.0 * std::numbers::pi / (8.0 * p[P::frp] * *o.omegaD);
    const LinearModel m = buildLinearModel(p, o);
    EXPECT_NEAR(m.pumpDamping, ceq, 1e-12 * ceq);
    const int heave = m.inputIndex("heave");
    const int rod = m.outputIndex("rod_end");
    const int n = 1501;
    const double w0 = p[P::w_min], w1 = p[P::w_max];
    double j = 0.0;
    for (int i = 0; i < n; ++i) {
        const double w = w0 + (w1 - w0) * i / (n - 1);
        const std::complex<double> h =
            transferAt(m, heave, w / (2.0 * std::numbers::pi))[static_cast<std::size_t>(rod)];
        const double f = jonswapSpectrum(w, p[P::Hs], p[P::Tp], p[P::gamma]) * std::norm(h);
        j += (i == 0 || i == n - 1 ? 0.5 : 1.0) * f;
    }
    return j * (w1 - w0) / (n - 1);
}

}  // namespace

TEST(FeedForwardSpectrum, ChainIsTheLinearModelsRodEnd) {
    // 1 + ks2 (1 + ks3 s) R(s) of feedforward.cpp is the linear model's rod_end/heave
    const Params p = jonswapParams(1.2, 10, 3.3, 0.07);
    const double ceq = 5.0;
    LinearOptions o;
    o.omegaD = 0.6;
    o.amplitude = ceq * 3.0 * std::numbers::pi / (8.0 * p[P::frp] * 0.6);
    const LinearModel m = buildLinearModel(p, o);
    for (double w : {0.25, 0.63, 1.0, 2.0, 5.0}) {
        const auto h = transferAt(m, m.inputIndex("heave"), w / (2 * std::numbers::pi));
        const std::complex<double> rod = h[static_cast<std::size_t>(m.outputIndex("rod_end"))];
        const std::complex<double> mine = 1.0 + p[P::ks2] *
                                                    (1.0 + p[P::ks3] * std::complex<double>(0, w)) *
                                                    feedForwardPlant(p, w, ceq);
        EXPECT_LT(std::abs(rod - mine), 1e-9 * std::abs(mine) + 1e-13) << w;
    }
}

TEST(FeedForwardSpectrum, NeverWorseThanSingleOnTheSpectrumWeightedError) {
    struct Case {
        double hs, tp, gamma, tau;
    };
    const Case cases[] = {{1.2, 10, 3.3, 0.07}, {1.2, 10, 1.0, 0.07}, {3.0, 7, 3.3, 0.09},
                          {0.5, 14, 10, 0.05},  {2.0, 12, 2.0, 0.0},  {4.0, 5, 5.0, 0.15},
                          {1.0, 20, 1.0, 0.12}};
    for (const Case& c : cases) {
        const Params p = jonswapParams(c.hs, c.tp, c.gamma, c.tau);
        const SpectrumSamples s = jonswapSamples(p);
        const double ceq = spectrumPumpDamping(p, s);
        const FeedForwardGains single = designFeedForwardSingle(p);
        const FeedForwardGains spec = designFeedForwardSpectrum(p);
        const double jSingle = independentJ(p, single, ceq);
        const double jSpec = independentJ(p, spec, ceq);
        std::printf(
            "Hs %.1f Tp %4.1f gamma %4.1f tau %.2f: single ks2 %.6f ks3 %.6f J %.4e m^2 | "
            "spectrum ks2 %.6f ks3 %.6f J %.4e m^2 (%.3g x)\n",
            c.hs, c.tp, c.gamma, c.tau, single.ks2, single.ks3, jSingle, spec.ks2, spec.ks3, jSpec,
            jSingle / jSpec);
        EXPECT_LE(jSpec, jSingle) << c.hs << " " << c.tp << " " << c.gamma << " " << c.tau;
        // the design's own J agrees with the independent quadrature (same integrand)
        EXPECT_NEAR(feedForwardError(p, s, ceq, spec), jSpec, 1e-3 * jSpec);
        // and it is a minimum: small moves of either gain do not lower it
        for (double d : {-1e-3, 1e-3}) {
            EXPECT_GE(feedForwardError(p, s, ceq, {spec.ks2 + d, spec.ks3}),
                      feedForwardError(p, s, ceq, spec));
            EXPECT_GE(feedForwardError(p, s, ceq, {spec.ks2, spec.ks3 + d}),
                      feedForwardError(p, s, ceq, spec));
        }
    }
}

TEST(FeedForwardSpectrum, NarrowSpectrumApproachesTheSingleFrequencyDesign) {
    const Params p = jonswapParams(1.2, 10, 3.3, 0.07);
    const double wp = 2.0 * std::numbers::pi / 10.0;
    const double ceq = 6.0;
    const FeedForwardGains single = designFeedForwardAt(p, wp, ceq);
    // a Gaussian spectrum about wp of relative width sigma: the error shrinks like sigma^2
    double last = 1e300;
    for (double sigma : {0.1, 0.01, 0.001}) {
        SpectrumSamples s;
        for (int i = -200; i <= 200; ++i) {
            const double x = i / 50.0;  // +-4 sigma
            s.omega.push_back(wp * (1.0 + sigma * x));
            s.weight.push_back(std::exp(-0.5 * x * x));
        }
        const FeedForwardGains g = designFeedForwardOver(p, s, ceq);
        const double err = std::hypot(g.ks2 - single.ks2, g.ks3 - single.ks3);
        std::printf("sigma %.3f: ks2 %.9f ks3 %.9f |d| %.3e\n", sigma, g.ks2, g.ks3, err);
        EXPECT_LT(err, 0.5 * last);
        last = err;
    }
    EXPECT_LT(last, 1e-6);
    // JONSWAP: a sharper peak (larger gamma) brings the design closer to 6.3 at Tp with the
    // same pump damping
    double lastJ = 1e300;
    for (double gamma : {1.0, 3.3, 10.0}) {
        Params q = p;
        q.set(P::gamma, gamma);
        const SpectrumSamples s = jonswapSamples(q);
        const double c = spectrumPumpDamping(q, s);
        const FeedForwardGains ref = designFeedForwardAt(q, wp, c);
        const FeedForwardGains g = designFeedForwardOver(q, s, c);
        const double err = std::hypot(g.ks2 - ref.ks2, g.ks3 - ref.ks3);
        std::printf("gamma %4.1f: ks2 %.6f ks3 %.6f vs 6.3 at Tp ks2 %.6f ks3 %.6f\n", gamma, g.ks2,
                    g.ks3, ref.ks2, ref.ks3);
        EXPECT_LT(err, lastJ);
        lastJ = err;
    }
}

TEST(FeedForwardSpectrum, RegularSeaAndSingleKeepTheDesignRuleNumbers) {
    Params p;  // regular sea
    p.setFromString("ff_design", "spectrum");
    const FeedForwardGains a = designFeedForward(p);
    const FeedForwardGains b = designFeedForwardSingle(Params{});
    EXPECT_EQ(a.ks2, b.ks2);
    EXPECT_EQ(a.ks3, b.ks3);
    EXPECT_NEAR(a.ks2, -0.9987735797, 1e-9);
    EXPECT_NEAR(a.ks3, 0.0606288004, 1e-9);
    Params j = presetById("J1").params;  // ff_design default "single" under JONSWAP
    EXPECT_EQ(designFeedForward(j).ks2, b.ks2);
    EXPECT_EQ(designFeedForward(j).ks3, b.ks3);
    // spectrum under JONSWAP: the spectrum design, also through ff_autotune in the constants
    j.setFromString("ff_design", "spectrum");
    j.set(P::ff_autotune, 1);
    const FeedForwardGains s = designFeedForwardSpectrum(j);
    EXPECT_EQ(designFeedForward(j).ks2, s.ks2);
    const ModelConstants c = buildModelConstants(j);
    EXPECT_EQ(c.ks2, s.ks2);
    EXPECT_EQ(c.ks3, s.ks3);
    EXPECT_NE(s.ks3, b.ks3);
}

TEST(FeedForwardSpectrum, ScenarioRoundTripWithFfDesign) {
    Scenario sc = presetById("J1");
    EXPECT_EQ(sc.params.ffDesign(), FeedForwardDesign::kSingle);
    sc.params.setFromString("ff_design", "spectrum");
    const std::string json = scenarioToJson(sc);
    EXPECT_NE(json.find("\"ff_design\": \"spectrum\""), std::string::npos);
    const Scenario back = parseScenario(json, "rt.json");
    EXPECT_EQ(back.params, sc.params);
    EXPECT_EQ(back.params.ffDesign(), FeedForwardDesign::kSpectrum);
    // a file that names it in the model section, and one with a wrong value
    const std::string ok = R"({"schema_version": 1, "model": {"ff_design": "spectrum"}})";
    EXPECT_EQ(parseScenario(ok).params.ffDesign(), FeedForwardDesign::kSpectrum);
    try {
        parseScenario(R"({"schema_version": 1, "model": {"ff_design": "broad"}})", "bad.json");
        FAIL() << "accepted ff_design = broad";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("\"single\" or \"spectrum\""), std::string::npos)
            << e.what();
    }
}

TEST(FeedForwardSpectrum, J1BitLoadIsLowerWithTheSpectrumDesign) {
    auto bitPP = [](const std::string& design) {
        Params p = presetById("J1").params;
        p.set(P::ff_autotune, 1);
        p.setFromString("ff_design", design);
        MetricsRecorder rec(p);
        runToEnd(p, rec);
        return metricValue(rec.metrics(), "bit_pp_kN");
    };
    const double single = bitPP("single");
    const double spectrum = bitPP("spectrum");
    std::printf("J1 bit_pp_kN: single %.4f, spectrum %.4f\n", single, spectrum);
    EXPECT_LT(spectrum, single);
}
