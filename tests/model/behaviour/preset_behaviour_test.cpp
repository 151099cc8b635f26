// The behaviour each preset must show (the paper's nine claims, docs/model.md "How the model
// is checked"), on the
// metric window [100, 300) s with the default parameters.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <cmath>
#include <string>
#include <vector>

#include "tests/model/preset_runs.h"

using namespace heavelab;
using heavelab::test::presetRun;

namespace {

double m(const char* id, const char* metric) { return presetRun(id).m(metric); }

// Stroke reversals: sign changes of the stroke rate (x8 - x2) in the window.
std::vector<double> strokeReversals(const char* id) {
    const auto& w = presetRun(id).window;
    std::vector<double> t;
    for (std::size_t i = 1; i < w.size(); ++i)
        if ((w[i - 1].strokeRate < 0) != (w[i].strokeRate < 0)) t.push_back(w[i].t);
    return t;
}

}  // namespace

// 1. Passive: the crown block floats, bit load varies 80-150 kN p-p, brief stick at reversals.
TEST(PresetBehaviour, PassiveFloatsAndVariesAbout100kN) {
    EXPECT_GT(m("P0", "comp_disp_pp_mm"), 100.0);
    EXPECT_LT(m("P0", "comp_disp_pp_mm"), 1000.0);
    EXPECT_GT(m("P0", "bit_pp_kN"), 80.0);
    EXPECT_LT(m("P0", "bit_pp_kN"), 150.0);
    // stick phases: the compensator moves with the vessel (|x8 - x2| within a few v_eps) for a
    // short spell around each reversal; 20 periods -> about 40 of them
    const auto& w = presetRun("P0").window;
    int phases = 0;
    double longest = 0, run = 0;
    for (std::size_t i = 0; i < w.size(); ++i) {
        const bool stuck = std::abs(w[i].strokeRate) < 3e-3;
        if (stuck) run += 0.005;
        if ((!stuck || i + 1 == w.size()) && run > 0) {
            if (run >= 0.02) ++phases;
            longest = std::max(longest, run);
            run = 0;
        }
    }
    EXPECT_GE(phases, 38);
    EXPECT_LE(phases, 42);
    EXPECT_LT(longest, 0.5) << "sticking is brief";
}

// 2. Active: compensator, block and bit move a few mm; bit load < 10 kN p-p; its steps happen at
// the stroke reversals.
TEST(PresetBehaviour, ActiveHoldsTheStringStill) {
    EXPECT_LT(m("A1", "bit_pp_kN"), 10.0);
    for (const char* d : {"comp_disp_pp_mm", "block_disp_pp_mm", "bit_disp_pp_mm"}) {
        EXPECT_LT(m("A1", d), 10.0) << d;
        EXPECT_GT(m("A1", d), 0.5) << d;
    }
    const auto& w = presetRun("A1").window;
    const auto rev = strokeReversals("A1");
    ASSERT_GE(rev.size(), 38u);
    ASSERT_LE(rev.size(), 42u);
    // the 40 largest bit-load jumps between samples all come within 1 s after a reversal (the
    // friction step reaches the bit through the string, whose lowest mode is ~0.6 Hz); reversals
    // are 5 s apart, so this is the signature of the steps, not a coincidence
    std::vector<std::pair<double, double>> jumps;
    for (std::size_t i = 1; i < w.size(); ++i) jumps.emplace_back(std::abs(w[i].bitLoad - w[i - 1].bitLoad), w[i].t);
    std::partial_sort(jumps.begin(), jumps.begin() + 40, jumps.end(), std::greater<>());
    for (int i = 0; i < 40; ++i) {
        const double t = jumps[i].second;
        double since = 1e9;
        for (double r : rev)
            if (r <= t) since = t - r;
        EXPECT_LT(since, 1.0) << "jump at t = " << t;
    }
}

// 3. The wire rope varies more than the bit, and has more high-frequency content.
TEST(PresetBehaviour, RopeVariesMoreThanTheBit) {
    for (const char* id : {"A1", "A2", "A3", "A4", "A5", "A6"}) {
        EXPECT_GT(m(id, "rope_pp_kN"), m(id, "bit_pp_kN")) << id;
        EXPECT_GT(m(id, "rope_hf_rms_kN"), m(id, "bit_hf_rms_kN")) << id;
    }
}

// 4. Softer formation, smaller bit-load variation; rope HF marginally up on the soft formation.
TEST(PresetBehaviour, SofterFormationSmallerVariation) {
    EXPECT_LT(m("A2", "bit_pp_kN"), m("A1", "bit_pp_kN"));
    EXPECT_LT(m("A1", "bit_pp_kN"), m("A3", "bit_pp_kN"));
    EXPECT_LT(m("A5", "bit_pp_kN"), m("A4", "bit_pp_kN"));
    EXPECT_LT(m("A4", "bit_pp_kN"), m("A6", "bit_pp_kN"));
    EXPECT_GT(m("A2", "rope_hf_rms_kN"), m("A1", "rope_hf_rms_kN"));
    EXPECT_GT(m("A2", "rope_hf_rms_kN"), m("A3", "rope_hf_rms_kN"));
}

// 5. At 100 m the very hard formation gives a jerky bit load; rope variation similar.
TEST(PresetBehaviour, ShallowVeryHardIsJerky) {
    EXPECT_GT(m("A6", "bit_hf_rms_kN"), m("A4", "bit_hf_rms_kN"));
    EXPECT_GT(m("A4", "bit_hf_rms_kN"), m("A5", "bit_hf_rms_kN"));
    const double a4 = m("A4", "rope_pp_kN"), a6 = m("A6", "rope_pp_kN");
    EXPECT_LT(std::abs(a4 - a6) / std::min(a4, a6), 0.25);
}

// 6. The impedance sub cuts the bit-load variation tenfold; the rope fluctuations remain.
TEST(PresetBehaviour, ImpedanceSubSmoothsTheBitNotTheRope) {
    for (auto [sub, plain] : {std::pair{"I1", "A3"}, std::pair{"I2", "A6"}}) {
        EXPECT_LE(m(sub, "bit_pp_kN"), 0.1 * m(plain, "bit_pp_kN")) << sub;
        EXPECT_NEAR(m(sub, "bit_mean_kN"), 60.0, 0.1) << sub;
        EXPECT_GE(m(sub, "rope_hf_rms_kN"), 0.95 * m(plain, "rope_hf_rms_kN")) << sub;
    }
    EXPECT_GT(m("I1", "rope_pp_kN"), 0.5 * m("A3", "rope_pp_kN"));
}

// 7. Linear seal friction removes the sharp rope spikes.
TEST(PresetBehaviour, LinearSealRemovesRopeSpikes) {
    EXPECT_LT(m("L1", "rope_hf_rms_kN"), 0.5 * m("A3", "rope_hf_rms_kN"));
}

// 8. With the literal Table A1 k_h, active compensation does nothing.
TEST(PresetBehaviour, LiteralKhIsNoBetterThanPassive) {
    EXPECT_GT(m("K0", "bit_pp_kN"), 0.8 * m("P0", "bit_pp_kN"));
}

// 9. Every active preset keeps the mean bit load within 0.05 kN of W, and stays on bottom.
TEST(PresetBehaviour, ActiveMeanAtWAndOnBottom) {
    for (const char* id : {"A1", "A2", "A3", "A4", "A5", "A6", "I1", "I2", "L1", "J1"}) {
        EXPECT_NEAR(m(id, "bit_mean_kN"), 60.0, 0.05) << id;
        EXPECT_EQ(m(id, "off_bottom_frac"), 0.0) << id;
        EXPECT_EQ(m(id, "liftoffs"), 0.0) << id;
    }
}

// Golden metrics: every shipped preset's metrics against tests/model/golden/metrics.json.
// Tolerance 2e-4 absolute (kN, mm, m) + 1e-5 relative, scaled by HEAVELAB_GOLDEN_TOL_SCALE:
// rounding-level changes (another LU, compiler or CPU) move the metrics by ~2e-5 kN and the spec
// puts integrator-to-integrator differences at <= 1e-4 kN, while any real model change moves
// them by far more. Regenerate after a reviewed model change with
//   HEAVELAB_UPDATE_GOLDEN=1 build/tests/model/heavelab_behaviour_tests --gtest_filter=Golden*
TEST(GoldenMetrics, EveryPresetMatchesTheReviewedFile) {
    const std::string path = HEAVELAB_GOLDEN_DIR "/metrics.json";
    nlohmann::ordered_json all;
    for (const Scenario& sc : presets())
        for (const auto& [k, v] : presetRun(sc.id).metrics) all[sc.id][k] = v;
    if (std::getenv("HEAVELAB_UPDATE_GOLDEN") != nullptr) {
        std::ofstream(path) << all.dump(2) << "\n";
        GTEST_SKIP() << "golden file rewritten: " << path;
    }
    std::ifstream in(path);
    ASSERT_TRUE(in) << "missing " << path;
    const nlohmann::json golden = nlohmann::json::parse(in);
    const char* scaleEnv = std::getenv("HEAVELAB_GOLDEN_TOL_SCALE");
    const double scale = scaleEnv != nullptr ? std::atof(scaleEnv) : 1.0;
    for (const Scenario& sc : presets()) {
        ASSERT_TRUE(golden.contains(sc.id)) << sc.id;
        for (const auto& [k, v] : presetRun(sc.id).metrics) {
            const double g = golden[sc.id][k].get<double>();
            EXPECT_NEAR(v, g, scale * (2e-4 + 1e-5 * std::abs(g))) << sc.id << " " << k;
        }
    }
}
