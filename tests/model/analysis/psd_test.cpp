// Welch PSD against closed forms: a sum of sines (peaks at their frequencies, peak areas A^2/2),
// white noise (level 2 sigma^2 dt), Parseval (integral = variance) and the stated resolution.
#include "model/analysis/psd.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

namespace heavelab {
namespace {

constexpr double kPi = std::numbers::pi;

double variance(const std::vector<double>& y) {
    double m = 0, s = 0;
    for (double v : y) m += v;
    m /= static_cast<double>(y.size());
    for (double v : y) s += (v - m) * (v - m);
    return s / static_cast<double>(y.size());
}

// Area of the density within +-half bins of frequency f.
double areaNear(const Psd& p, double f, int half) {
    const long k0 = std::lround(f / p.resolution);
    double a = 0;
    for (long k = k0 - half; k <= k0 + half; ++k)
        a += p.density[static_cast<std::size_t>(k)] * p.resolution;
    return a;
}

TEST(WelchPsd, SumOfSinesPeaksSitAtTheirFrequenciesWithAreaHalfTheAmplitudeSquared) {
    const double dt = 0.05;  // 20 Hz
    std::vector<double> y(40000);
    // frequencies off the bin grid on purpose: the Hann window's leakage stays within +-3 bins
    for (std::size_t i = 0; i < y.size(); ++i) {
        const double t = static_cast<double>(i) * dt;
        y[i] =
            3.0 + 2.0 * std::sin(2 * kPi * 0.1037 * t) + 0.5 * std::sin(2 * kPi * 1.713 * t + 0.3);
    }
    const Psd p = welchPsd(y, dt);
    EXPECT_EQ(p.segmentLength, 8192u);
    EXPECT_NEAR(p.resolution, 20.0 / 8192.0, 1e-15);
    EXPECT_EQ(p.segments, 8u);  // (40000 - 8192) / 4096 + 1
    // the largest bin below 1 Hz and above it
    std::size_t k1 = 1, k2 = 0;
    for (std::size_t k = 1; k < p.f.size(); ++k) {
        if (p.f[k] < 1.0 && p.density[k] > p.density[k1]) k1 = k;
        if (p.f[k] >= 1.0 && (k2 == 0 || p.density[k] > p.density[k2])) k2 = k;
    }
    EXPECT_NEAR(p.f[k1], 0.1037, p.resolution);
    EXPECT_NEAR(p.f[k2], 1.713, p.resolution);
    EXPECT_NEAR(areaNear(p, 0.1037, 3), 2.0 * 2.0 / 2, 0.01 * 2.0);
    EXPECT_NEAR(areaNear(p, 1.713, 3), 0.5 * 0.5 / 2, 0.01 * 0.125);
    // the mean is removed: bin 0 holds only the sines' leakage; the mean of 3 left in would put
    // 3^2 (sum w)^2 dt / sum w^2 = 9 (2 L / 3) dt = 2458 units^2/Hz there
    EXPECT_LT(p.density[0], 0.1);
}

TEST(WelchPsd, WhiteNoiseLevelIsTwiceTheVarianceTimesTheSampleInterval) {
    const double dt = 0.01, sigma = 1.5;
    std::mt19937 rng(7);
    std::normal_distribution<double> g(0.0, sigma);
    std::vector<double> y(1 << 17);
    for (double& v : y) v = g(rng);
    const Psd p = welchPsd(y, dt, {1024});
    double mean = 0;
    for (std::size_t k = 1; k + 1 < p.density.size(); ++k) mean += p.density[k];
    mean /= static_cast<double>(p.density.size() - 2);
    EXPECT_NEAR(mean, 2 * sigma * sigma * dt, 0.02 * 2 * sigma * sigma * dt);
    EXPECT_EQ(p.segments, 255u);  // 2 * 128 - 1
}

TEST(WelchPsd, IntegralOfTheDensityIsTheVariance) {
    const double dt = 0.005;
    std::mt19937 rng(3);
    std::normal_distribution<double> g(0.0, 1.0);
    std::vector<double> y(60000);
    double lp = 0;  // a coloured record: white noise through a first-order low-pass, plus a sine
    for (std::size_t i = 0; i < y.size(); ++i) {
        lp += 0.05 * (g(rng) - lp);
        y[i] = 40.0 + lp + 0.2 * std::sin(2 * kPi * 0.7 * static_cast<double>(i) * dt);
    }
    const Psd p = welchPsd(y, dt);
    double integral = 0;
    for (double d : p.density) integral += d * p.resolution;
    EXPECT_NEAR(integral, variance(y), 0.02 * variance(y));
}

TEST(WelchPsd, ResolutionPicksTheShortestPowerOfTwoSegmentFineEnough) {
    EXPECT_EQ(segmentLengthForResolution(0.01, 0.005), 32768u);  // 1 / (0.01 * 0.005) = 20000
    EXPECT_EQ(segmentLengthForResolution(0.1, 0.05), 256u);      // 200
    EXPECT_EQ(segmentLengthForResolution(1e3, 0.05), 8u);
    EXPECT_EQ(defaultSegmentLength(40000), 8192u);
    EXPECT_EQ(defaultSegmentLength(7), 0u);
}

TEST(WelchPsd, RecordShorterThanOneSegmentIsRefusedNamingBothLengths) {
    const std::vector<double> y(100, 1.0);
    try {
        (void)welchPsd(y, 0.1, {256});
        FAIL() << "accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("256 samples"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("100 samples"), std::string::npos) << e.what();
    }
}

TEST(WelchPsd, DescriptionStatesWindowOverlapSegmentAndResolution) {
    std::vector<double> y(4096, 0.0);
    const Psd p = welchPsd(y, 0.005, {1024});
    EXPECT_EQ(describePsd(p),
              "Welch PSD: Hann window, 50 % overlap, 1024-sample segments (5.12 s), 7 averaged, "
              "resolution 0.1953 Hz");
}

TEST(WelchPsd, UnitTokenSquaresTheSiUnit) {
    EXPECT_EQ(psdUnitToken("N"), "N2");
    EXPECT_EQ(psdUnitToken("m"), "m2");
    EXPECT_EQ(psdUnitToken("Pa"), "Pa2");
    EXPECT_EQ(psdUnitToken("m/s"), "m2_per_s2");
}

}  // namespace
}  // namespace heavelab
