// Peak statistics against closed forms: a sine (every crest its amplitude, T_z its period) and a
// Gaussian narrow-band process of known sigma and T_z (a sum of many sines with random phases in
// a 10 % band): crest exceedance vs Rayleigh, the MPM formula, and the MPM against block maxima:
// independent crests would give P(max <= MPM) = (1 - 1/N)^N; the crests of a narrow-band record
// come in groups, so its maxima stay below the MPM more often — the MPM errs on the safe side.
#include "model/analysis/peak_statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

namespace heavelab {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(PeakStatistics, SineHasOneCrestPerPeriodAtItsAmplitude) {
    const double dt = 0.01;
    std::vector<double> y(100000);  // 1000 s, 100 periods of 10 s
    for (std::size_t i = 0; i < y.size(); ++i)
        y[i] = 5.0 + 2.0 * std::sin(2 * kPi * 0.1 * static_cast<double>(i) * dt + 0.4);
    const PeakStatistics s = peakStatistics(y, dt);
    EXPECT_NEAR(s.mean, 5.0, 1e-6);
    EXPECT_NEAR(s.std, 2.0 / std::sqrt(2.0), 1e-6);
    EXPECT_NEAR(s.upcrossingPeriod, 10.0, 1e-9);  // 100 up-crossings in 1000 s
    ASSERT_EQ(s.crests.size(), 99u);              // complete cycles only
    for (double a : s.crests) EXPECT_NEAR(a, 2.0, 1e-5);
    EXPECT_NEAR(s.observedMax, 7.0, 1e-5);
    EXPECT_NEAR(s.observedMin, 3.0, 1e-5);
    EXPECT_NEAR(mostProbableMinimum(s, 10800.0),
                5.0 - std::sqrt(2.0) * std::sqrt(2 * std::log(1080.0)), 1e-6);
    EXPECT_NEAR(mostProbableMaximum(s, 10800.0),
                5.0 + std::sqrt(2.0) * std::sqrt(2 * std::log(1080.0)), 1e-6);
    EXPECT_TRUE(std::isnan(mostProbableMaximum(s, 5.0)));  // fewer than one crest
}

TEST(PeakStatistics, RayleighExceedanceAndCurvePlottingPositions) {
    EXPECT_DOUBLE_EQ(rayleighExceedance(0.0, 1.0), 1.0);
    EXPECT_NEAR(rayleighExceedance(2.0, 1.0), std::exp(-2.0), 1e-15);
    PeakStatistics s;
    s.std = 1.0;
    s.crests = {3.0, 2.0, 1.0};
    const auto c = exceedanceCurve(s);
    ASSERT_EQ(c.size(), 3u);
    EXPECT_DOUBLE_EQ(c[0].empirical, 0.25);
    EXPECT_DOUBLE_EQ(c[2].empirical, 0.75);
    EXPECT_NEAR(c[1].rayleigh, std::exp(-2.0), 1e-15);
}

// sigma = 1, components between 0.095 and 0.105 Hz, 100 000 s at 2 Hz (about 10 000 crests)
struct NarrowBand {
    std::vector<double> y;
    double dt = 0.5;
    double tz = 0;  // sqrt(m0 / m2)
    NarrowBand() {
        constexpr int kComponents = 100;
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> f(0.095, 0.105), ph(0, 2 * kPi);
        const double a = std::sqrt(2.0 / kComponents);  // sum a^2 / 2 = 1
        y.assign(200000, 0.0);
        double m2 = 0;
        for (int c = 0; c < kComponents; ++c) {
            const double fc = f(rng), p = ph(rng);
            m2 += a * a / 2 * fc * fc;
            // the sine by a rotation recurrence: exact to rounding, far cheaper than std::sin
            const std::complex<double> step = std::polar(1.0, 2 * kPi * fc * dt);
            std::complex<double> z = std::polar(a, p);
            for (double& v : y) {
                v += z.imag();
                z *= step;
            }
        }
        tz = std::sqrt(1.0 / m2);
    }
};

const NarrowBand& narrowBand() {
    static const NarrowBand nb;
    return nb;
}

TEST(PeakStatistics, NarrowBandGaussianCrestsFollowRayleigh) {
    const NarrowBand& nb = narrowBand();
    const PeakStatistics s = peakStatistics(nb.y, nb.dt);
    EXPECT_NEAR(s.std, 1.0, 0.02);
    EXPECT_NEAR(s.upcrossingPeriod, nb.tz, 0.01 * nb.tz);
    const double n = static_cast<double>(s.crests.size());
    for (double x : {1.0, 1.5, 2.0, 2.5}) {
        const double empirical =
            static_cast<double>(
                std::count_if(s.crests.begin(), s.crests.end(), [x](double a) { return a > x; })) /
            n;
        EXPECT_NEAR(empirical, rayleighExceedance(x, 1.0),
                    (x < 2.2 ? 0.12 : 0.3) * rayleighExceedance(x, 1.0))
            << "level " << x << " sigma";
    }
}

TEST(PeakStatistics, NarrowBandMpmIsTheClosedFormAndBoundsBlockMaximaOnTheSafeSide) {
    const NarrowBand& nb = narrowBand();
    const PeakStatistics s = peakStatistics(nb.y, nb.dt);
    EXPECT_NEAR(mostProbableMaximum(s, 10800.0), std::sqrt(2 * std::log(10800.0 / nb.tz)), 0.02);
    // blocks of 500 s (about 50 crests): 36 % of the maxima would stay below the MPM were the
    // crests independent; grouped crests of this 10 % band keep about 80 % below it
    const double block = 500.0;
    const double mpm = mostProbableMaximum(s, block);
    const auto perBlock = static_cast<std::size_t>(block / nb.dt);
    int below = 0, blocks = 0;
    for (std::size_t b = 0; b + perBlock <= nb.y.size(); b += perBlock, ++blocks)
        if (*std::max_element(nb.y.begin() + static_cast<long>(b),
                              nb.y.begin() + static_cast<long>(b + perBlock)) <= mpm)
            ++below;
    const double crests = block / s.upcrossingPeriod;
    const double independent = std::pow(1.0 - 1.0 / crests, crests);
    const double fraction = static_cast<double>(below) / blocks;
    EXPECT_GT(fraction, independent) << blocks << " blocks";
    EXPECT_LT(fraction, 0.95) << blocks << " blocks";  // yet a sharp estimate, not a far bound
}

}  // namespace
}  // namespace heavelab
