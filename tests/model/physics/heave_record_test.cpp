// Measured heave (heave_type = file): the reader's refusals with the line number, the quintic
// Hermite interpolant against a sampled sine (with and without the rate columns), the continuity
// of the acceleration between rows, and the run on a file sampled at 10 Hz from a regular wave
// against the regular-wave run's bit-load and rope-load metrics.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "model/physics/heave_record.h"
#include "model/run/simulation.h"
#include "tests/model/test_files.h"

using namespace heavelab;

namespace {

constexpr double kPi = std::numbers::pi;

// a sin(omega t) sampled every dt on [0, tEnd], optionally with its rate columns
std::string sineCsv(double a, double period, double dt, double tEnd, bool rates) {
    const double w = 2 * kPi / period;
    std::string out = rates ? "t_s,heave_m,velocity_m_s,acceleration_m_s2\n" : "t_s,heave_m\n";
    char line[160];
    for (int i = 0; i * dt <= tEnd + 1e-9; ++i) {
        const double t = i * dt;
        if (rates)
            std::snprintf(line, sizeof line, "%.17g,%.17g,%.17g,%.17g\n", t, a * std::sin(w * t),
                          a * w * std::cos(w * t), -a * w * w * std::sin(w * t));
        else
            std::snprintf(line, sizeof line, "%.17g,%.17g\n", t, a * std::sin(w * t));
        out += line;
    }
    return out;
}

using test::writeTemp;

std::string refusal(const std::string& text) {
    return test::refusalOf([&] { parseHeaveRecord(text, "mru.csv"); });
}

MetricList metricsOf(const Params& p) {
    MetricsRecorder rec(p);
    runToEnd(p, rec);
    return rec.metrics();
}

}  // namespace

TEST(HeaveRecord, RefusalsNameTheLine) {
    const std::string h = "t_s,heave_m\n";
    EXPECT_EQ(refusal(h + "0,0\n0.1,0.1\n0.1,0.2\n0.3,0\n"),
              "mru.csv: line 4: t_s = 0.1 does not increase (line 3 has 0.1)");
    EXPECT_EQ(refusal(h + "0,0\n0.2,0.1\n0.1,0.2\n0.3,0\n"),
              "mru.csv: line 4: t_s = 0.1 does not increase (line 3 has 0.2)");
    EXPECT_EQ(refusal(h + "0,0\n0.1,nan\n0.2,0.2\n0.3,0\n"),
              "mru.csv: line 3: heave_m = 'nan' is not a finite number");
    EXPECT_EQ(refusal(h + "0,0\n0.1,0.1\n2.1,0.2\n2.2,0\n"),
              "mru.csv: line 4: a gap of 2 s after line 3 (at most 1 s between rows)");
    EXPECT_EQ(refusal(h + "0,0\n0.1,0.1\n0.2,0.2\n"), "mru.csv: 3 rows; a heave file needs at least 4");
    EXPECT_NE(refusal("t_s,heave_m,velocity_m_s\n0,0,0\n").find("the header must be"),
              std::string::npos);
}

TEST(HeaveRecord, InterpolantFollowsASampledSineWithAndWithoutRates) {
    const double a = 0.6, w = 2 * kPi / 10.0;
    const HeaveRecord full = parseHeaveRecord(sineCsv(a, 10.0, 0.1, 60.0, true), "full");
    const HeaveRecord bare = parseHeaveRecord(sineCsv(a, 10.0, 0.1, 60.0, false), "bare");
    EXPECT_TRUE(full.ratesGiven);
    EXPECT_FALSE(bare.ratesGiven);
    double worstZ = 0, worstA = 0;
    for (double t = 0.5; t < 59.5; t += 0.0137) {
        for (const HeaveRecord* r : {&full, &bare}) {
            const HeaveSample s = heaveRecordAt(*r, t);
            worstZ = std::max(worstZ, std::abs(s.z - a * std::sin(w * t)));
            worstA = std::max(worstA, std::abs(s.zdd + a * w * w * std::sin(w * t)));
        }
    }
    // the spline through 100 rows a period: position error of order (h omega)^4 / 384 of the
    // amplitude, its second derivative (h omega)^2 / 12 = 3.3e-4 of the acceleration amplitude
    EXPECT_LT(worstZ, 1e-6 * a);
    EXPECT_LT(worstA, 5e-4 * a * w * w);
    // with the rate columns the quintic is exact to (h omega)^6: far closer
    double worstFullA = 0;
    for (double t = 0.5; t < 59.5; t += 0.0137)
        worstFullA = std::max(worstFullA,
                              std::abs(heaveRecordAt(full, t).zdd + a * w * w * std::sin(w * t)));
    EXPECT_LT(worstFullA, 1e-6 * a * w * w);
}

TEST(HeaveRecord, AccelerationIsContinuousAtTheRowsWithoutRateColumns) {
    // a jagged record: the interpolant must still be C2 at every row
    const HeaveRecord r = parseHeaveRecord(
        "t_s,heave_m\n0,0\n0.1,0.3\n0.25,-0.2\n0.3,0.1\n0.5,0.4\n0.6,-0.1\n", "jagged");
    for (std::size_t i = 1; i + 1 < r.t.size(); ++i) {
        const HeaveSample lo = heaveRecordAt(r, r.t[i] - 1e-9);
        const HeaveSample hi = heaveRecordAt(r, r.t[i] + 1e-9);
        EXPECT_NEAR(lo.z, hi.z, 1e-7);
        EXPECT_NEAR(lo.zd, hi.zd, 1e-6);
        EXPECT_NEAR(lo.zdd, hi.zdd, 1e-4) << "row " << i;
    }
}

TEST(HeaveRecord, RunTimeStartsAtTheFirstRowAndTEndMustBeInside) {
    const HeaveRecord r =
        parseHeaveRecord("t_s,heave_m\n1000,0\n1000.5,0.1\n1001,0.2\n1001.5,0\n", "abs");
    EXPECT_EQ(r.t.front(), 0.0);
    EXPECT_EQ(r.duration(), 1.5);
    const std::string path = writeTemp("mru_short.csv", sineCsv(0.6, 10.0, 0.1, 50.0, false));
    Params p = presetById("A1").params;
    p.setFromString("heave_type", "file");
    p.setFromString("heave_file", path);
    p.set(P::t_end, 50.0);
    p.set(P::t_win0, 20.0);
    EXPECT_NO_THROW(p.validate());
    p.set(P::t_end, 60.0);
    const std::string why = test::refusalOf([&] { p.validate(); }, "no error");
    EXPECT_NE(why.find("'t_end' = 60 s is beyond the heave file's last time, 50 s"),
              std::string::npos)
        << why;
    p.set(P::t_end, 50.0);
    p.setFromString("vessel", "semisub");
    EXPECT_THROW(p.validate(), std::invalid_argument);  // a measured heave has no vessel
}

TEST(HeaveRecord, TenHertzFileOfARegularWaveReproducesItsBitAndRopeLoadMetrics) {
    const Params reg = presetById("A1").params;
    const double tEnd = reg[P::t_end];
    const std::string full = writeTemp(
        "mru_full.csv", sineCsv(reg[P::heave_amp], reg[P::heave_T], 0.1, tEnd + 1, true));
    const std::string bare = writeTemp(
        "mru_bare.csv", sineCsv(reg[P::heave_amp], reg[P::heave_T], 0.1, tEnd + 1, false));
    Params withRates = reg;
    withRates.setFromString("heave_type", "file");
    withRates.setFromString("heave_file", full);
    Params positions = withRates;
    positions.setFromString("heave_file", bare);
    const MetricList mr = metricsOf(reg), ma = metricsOf(withRates), mb = metricsOf(positions);
    for (const char* m : {"bit_pp_kN", "bit_std_kN", "rope_pp_kN", "rope_std_kN"}) {
        const double r = metricValue(mr, m), a = metricValue(ma, m), b = metricValue(mb, m);
        EXPECT_NEAR(a / r, 1.0, 0.01) << m;
        EXPECT_NEAR(b / r, 1.0, 0.01) << m;
        EXPECT_NEAR(a / b, 1.0, 0.01) << m;
        RecordProperty(std::string(m) + "_file_over_regular", std::to_string(b / r));
    }
}
