// Metric definitions against closed forms on synthetic signals.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <cmath>
#include <complex>
#include <vector>

#include "model/analysis/metrics.h"

using namespace heavelab;

namespace {
std::vector<double> sines(std::size_t n, double dt, std::vector<std::pair<double, double>> comps) {
    std::vector<double> y(n);
    for (std::size_t k = 0; k < n; ++k)
        for (auto [a, f] : comps) y[k] += a * std::sin(2 * std::numbers::pi * f * static_cast<double>(k) * dt);
    return y;
}
}  // namespace

TEST(HighFrequencyRms, SineAboveTheCutOffGivesAmplitudeOverRootTwo) {
    const auto y = sines(40000, 0.005, {{3.0, 1.9}});
    EXPECT_NEAR(highFrequencyRms(y, 0.005, 1.0), 3.0 / std::sqrt(2.0), 1e-9);
}

TEST(HighFrequencyRms, SineBelowTheCutOffAndOffsetsGiveZero) {
    auto y = sines(40000, 0.005, {{100.0, 0.1}, {5.0, 0.995}});
    for (double& v : y) v += 60.0;
    EXPECT_NEAR(highFrequencyRms(y, 0.005, 1.0), 0.0, 1e-9);
}

TEST(HighFrequencyRms, BinAtExactlyTheCutOffCounts) {
    const auto y = sines(40000, 0.005, {{2.0, 1.0}, {7.0, 0.3}});
    EXPECT_NEAR(highFrequencyRms(y, 0.005, 1.0), 2.0 / std::sqrt(2.0), 1e-9);
}

// Parseval form against a direct O(N^2) DFT with the mirror bins zeroed and inverted.
TEST(HighFrequencyRms, AgreesWithDirectDftFilterOnAnOddLengthNoisySignal) {
    const std::size_t n = 301;
    const double dt = 0.01;
    std::vector<double> y(n);
    unsigned s = 7;
    for (auto& v : y) {
        s = s * 1103515245u + 12345u;
        v = static_cast<double>(s % 1000) / 1000.0;
    }
    double mean = 0;
    for (double v : y) mean += v;
    mean /= n;
    std::vector<std::complex<double>> Y(n);
    for (std::size_t m = 0; m < n; ++m)
        for (std::size_t k = 0; k < n; ++k)
            Y[m] += (y[k] - mean) * std::polar(1.0, -2 * std::numbers::pi * double(m * k % n) / n);
    for (std::size_t m = 0; m < n; ++m) {
        const std::size_t mm = std::min(m, n - m);
        if (static_cast<double>(mm) / (static_cast<double>(n) * dt) < 5.0) Y[m] = 0;
    }
    double acc = 0;
    for (std::size_t k = 0; k < n; ++k) {
        std::complex<double> v = 0;
        for (std::size_t m = 0; m < n; ++m) v += Y[m] * std::polar(1.0, 2 * std::numbers::pi * double(m * k % n) / n);
        acc += std::norm(v / double(n));
    }
    EXPECT_NEAR(highFrequencyRms(y, dt, 5.0), std::sqrt(acc / n), 1e-12);
}

TEST(Metrics, StatisticsLiftOffsAndOffBottomFraction) {
    // bit load 0, 10, 0, 0, 20, 30 kN -> two lift-offs (10->0 ... and none at the end)
    std::vector<MetricSample> w;
    for (double b : {0.0, 10e3, 0.0, 0.0, 20e3, 30e3}) w.push_back({b, 1e6 + b, 0.1, 0, -1, 0, 0, 0});
    const MetricList m = computeMetrics(w, 0.005, 1.0, false);
    EXPECT_DOUBLE_EQ(metricValue(m, "bit_mean_kN"), 10.0);
    EXPECT_DOUBLE_EQ(metricValue(m, "bit_pp_kN"), 30.0);
    EXPECT_DOUBLE_EQ(metricValue(m, "bit_min_kN"), 0.0);
    EXPECT_DOUBLE_EQ(metricValue(m, "bit_max_kN"), 30.0);
    EXPECT_NEAR(metricValue(m, "bit_std_kN"), std::sqrt((100 + 0 + 100 + 100 + 100 + 400) / 6.0), 1e-12);
    EXPECT_DOUBLE_EQ(metricValue(m, "off_bottom_frac"), 0.5);
    EXPECT_DOUBLE_EQ(metricValue(m, "liftoffs"), 1.0);
    EXPECT_DOUBLE_EQ(metricValue(m, "rope_mean_kN"), 1010.0);
    EXPECT_THROW(metricValue(m, "sub_z_mean_m"), std::out_of_range);
}

TEST(Metrics, NamesAreExactlyTheDocumentedOnes) {
    const std::vector<std::string> expected{
        "bit_mean_kN", "bit_pp_kN", "bit_std_kN", "bit_min_kN", "bit_max_kN", "off_bottom_frac",
        "liftoffs", "bit_hf_rms_kN", "rope_mean_kN", "rope_pp_kN", "rope_std_kN", "rope_hf_rms_kN",
        "stroke_pp_m", "act_force_pp_kN", "act_force_mean_kN", "bit_disp_pp_mm", "comp_disp_pp_mm",
        "block_disp_pp_mm", "sub_z_mean_m", "sub_z_pp_mm"};
    std::vector<MetricSample> w(4, MetricSample{1, 1, 1, 1, 1, 1, 1, 1});
    const MetricList m = computeMetrics(w, 0.005, 1.0, true);
    ASSERT_EQ(m.size(), expected.size());
    for (std::size_t i = 0; i < m.size(); ++i) EXPECT_EQ(m[i].first, expected[i]);
}

TEST(MetricWindow, Is100To300SecondsWith40000Samples) {
    const Params p;
    const MetricWindow w = metricWindow(p);
    EXPECT_EQ(w.k0, 20000);
    EXPECT_EQ(w.k1, 60000);
}

TEST(MetricWindow, ShortRunUsesTheSecondHalf) {
    Params p;
    p.set(P::t_end, 60);
    const MetricWindow w = metricWindow(p);
    EXPECT_EQ(w.k0, 6000);
    EXPECT_EQ(w.k1, 12000);
}

TEST(Metrics, NameListMatchesComputedMetrics) {
    EXPECT_EQ(metricNames(false).size(), 18u);
    EXPECT_EQ(metricNames(true).size(), 20u);
    EXPECT_EQ(metricNames(true).back(), "sub_z_pp_mm");
}
