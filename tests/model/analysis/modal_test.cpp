// Linearised modal analysis against the reference mode table and the sub's local frequency
// (paper eq. (10)).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <string>
#include <vector>

#include "model/analysis/modal.h"
#include "model/io/scenario.h"

using namespace heavelab;

struct ModalRow {
    const char* id;
    std::vector<std::pair<double, double>> modes;  // (f_n Hz, zeta)
};

class ModalTable : public ::testing::TestWithParam<ModalRow> {};

TEST_P(ModalTable, MatchesTheReferenceModes) {
    const ModalRow& r = GetParam();
    const ModalResult m = calcModes(presetById(r.id).params);
    ASSERT_EQ(m.modes.size(), r.modes.size());
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
        // the table is printed to 3 decimals
        EXPECT_NEAR(m.modes[i].freqHz, r.modes[i].first, 0.0006) << r.id << " mode " << i;
        EXPECT_NEAR(m.modes[i].damping, r.modes[i].second, 0.0006) << r.id << " mode " << i;
        double maxAbs = 0;
        for (double v : m.modes[i].shape) maxAbs = std::max(maxAbs, std::abs(v));
        EXPECT_NEAR(maxAbs, 1.0, 1e-12);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Presets, ModalTable,
    ::testing::Values(
        ModalRow{"P0", {{0.337, 0.126}, {0.891, 0.085}, {1.497, 0.033}, {2.404, 0.074}}},
        ModalRow{"A1", {{0.601, 0.111}, {1.192, 0.042}, {1.924, 0.017}, {4.319, 0.045}}},
        ModalRow{"A2", {{0.462, 0.158}, {1.163, 0.038}, {1.924, 0.017}, {4.319, 0.045}}},
        ModalRow{"A3", {{0.814, 0.057}, {1.317, 0.053}, {1.927, 0.017}, {4.319, 0.045}}},
        ModalRow{"A4", {{0.724, 0.121}, {1.611, 0.027}, {4.311, 0.045}, {12.837, 0.002}}},
        ModalRow{"A5", {{0.573, 0.155}, {1.604, 0.027}, {4.311, 0.045}, {12.837, 0.002}}},
        ModalRow{"A6", {{1.027, 0.081}, {1.640, 0.030}, {4.311, 0.045}, {12.837, 0.002}}},
        ModalRow{"I1", {{0.387, 0.044}, {1.155, 0.019}, {1.923, 0.017}, {4.319, 0.045}, {8.753, 0.792}}},
        ModalRow{"I2", {{0.500, 0.036}, {1.601, 0.022}, {4.311, 0.045}, {8.753, 0.792}, {12.837, 0.002}}}),
    [](const auto& row) { return std::string(row.param.id); });

TEST(SubLocalFrequency, IsFiftyFiveRadPerSecondOnVeryHardRock) {
    const Params p = presetById("I1").params;
    EXPECT_NEAR(subLocalFrequency(p), 55.0, 0.05);
    EXPECT_NEAR(subLocalFrequency(p) / (2 * std::numbers::pi), 8.75, 0.01);
    EXPECT_NEAR(calcModes(p).omegaBs, std::sqrt((3.0e4 + 3.6e6) / 1200.0), 1e-12);
}

// Independent closed form: a single mass on a spring to ground, everything else rigidly small.
TEST(ModalAnalysis, UndampedTwoSpringLimitMatchesHandCalculation) {
    // with the sub, the sub-and-bit mode tends to sqrt((k_bs + k6)/m_bs) when m_bs is light
    Params p = presetById("I1").params;
    p.set(P::m_bs, 10);
    p.set(P::c6, 0);
    p.set(P::F_bs, 0);
    const ModalResult m = calcModes(p);
    EXPECT_NEAR(m.modes.back().freqHz, std::sqrt((3.0e4 + 3.6e6) / 10.0) / (2 * std::numbers::pi), 0.01);
    EXPECT_NEAR(m.modes.back().damping, 0.0, 1e-3);
}
