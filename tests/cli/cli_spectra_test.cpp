// `heavelab-cli run --psd SIGNAL --psd-out FILE` and `--peaks FILE`: the heave spectrum of a
// regular wave against its amplitude, the peak statistics against the metrics of the same
// window and the MPM formula, and the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace heavelab::cli::test {
namespace {

using nlohmann::json;

// A1 with an 8 s wave of 0.6 m amplitude; the metric window 50 .. 150 s is past the 30 s ramp
const std::vector<std::string> kRegularWave{"run",   "--preset",  "A1",    "--t-end",  "150",
                                            "--set", "t_win0=50", "--set", "heave_T=8"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
    args.insert(args.end(), more.begin(), more.end());
    return args;
}

TEST(CliSpectra, HeavePsdOfARegularWaveHasItsPeakAreaAtItsFrequency) {
    TempDir tmp;
    const auto psd = tmp.path("heave_psd.csv");
    const auto r = runCli(with(kRegularWave, {"--psd", "heave", "--psd-out", psd.string()}), tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // 20 000 samples at 200 Hz: segments of 4096 samples, 50 % overlap -> 8 averaged
    EXPECT_NE(r.err.find("heave: Welch PSD: Hann window, 50 % overlap, 4096-sample segments (20.48 "
                         "s), 8 averaged, "
                         "resolution 0.04883 Hz"),
              std::string::npos)
        << r.err;
    const auto lines = splitLines(readFile(psd));
    ASSERT_EQ(lines.size(), 1u + 2049u);
    EXPECT_EQ(lines[0], "f_Hz,psd_m2_per_Hz");
    std::vector<double> f, p;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const auto cells = splitCsv(lines[i]);
        f.push_back(std::stod(cells[0]));
        p.push_back(std::stod(cells[1]));
    }
    const double df = f[1];
    EXPECT_DOUBLE_EQ(df, 200.0 / 4096.0);
    const auto k = static_cast<std::size_t>(std::lround(0.125 / df));
    double peak = 0, total = 0;
    for (std::size_t i = k - 3; i <= k + 3; ++i) peak += p[i] * df;
    for (double v : p) total += v * df;
    EXPECT_NEAR(peak, 0.6 * 0.6 / 2, 0.02 * 0.18);  // A^2 / 2
    EXPECT_NEAR(total, peak, 0.001 * peak);         // a pure sine: nothing elsewhere
}

TEST(CliSpectra, PeaksAgreeWithTheMetricsOfTheSameWindowAndTheMpmFormula) {
    TempDir tmp;
    const auto peaks = tmp.path("peaks.json");
    const auto r =
        runCli(with(kRegularWave, {"--peaks", peaks.string(), "--peaks-duration", "3600"}), tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const json m = json::parse(r.out);  // the metrics still on stdout, unchanged
    const json j = json::parse(readFile(peaks));
    EXPECT_EQ(j["duration_s"].get<double>(), 3600.0);
    EXPECT_DOUBLE_EQ(j["record_s"].get<double>(), 100.0);
    for (const char* sig : {"bit_load", "rope_load"}) {
        const std::string pre = std::string(sig) == "bit_load" ? "bit_" : "rope_";
        const json& s = j[sig];
        EXPECT_NEAR(s["mean_kN"].get<double>(), m[pre + "mean_kN"].get<double>(), 1e-9 * 1e3)
            << sig;
        EXPECT_NEAR(s["std_kN"].get<double>(), m[pre + "std_kN"].get<double>(), 1e-9 * 1e3) << sig;
        const double mean = s["mean_kN"].get<double>(), sd = s["std_kN"].get<double>();
        const double tz = s["upcrossing_period_s"].get<double>();
        EXPECT_NEAR(s["mpm_kN"].get<double>(), mean + sd * std::sqrt(2 * std::log(3600 / tz)),
                    1e-9 * mean)
            << sig;
        EXPECT_NEAR(s["most_probable_min_kN"].get<double>(),
                    mean - sd * std::sqrt(2 * std::log(3600 / tz)), 1e-9 * mean)
            << sig;
        EXPECT_EQ(s["exceedance"].size(), s["crests"].get<std::size_t>()) << sig;
    }
    // the bit load follows the 8 s wave: 12 or 13 up-crossings in 100 s, 12 complete cycles
    EXPECT_NEAR(j["bit_load"]["upcrossing_period_s"].get<double>(), 8.0, 0.5);
    EXPECT_EQ(j["bit_load"]["crests"].get<int>(), 12);
    EXPECT_NEAR(j["bit_load"]["observed_max_kN"].get<double>(), m["bit_max_kN"].get<double>(),
                1e-9);
    EXPECT_NEAR(j["bit_load"]["observed_min_kN"].get<double>(), m["bit_min_kN"].get<double>(),
                1e-9);
}

TEST(CliSpectra, BadPsdRequestsAreRefusedWithOneLineNamingTheOption) {
    TempDir tmp;
    const auto out = tmp.path("p.csv").string();
    struct Case {
        std::vector<std::string> extra;
        std::string expected;
    };
    const std::vector<Case> cases{
        {{"--psd", "bitload", "--psd-out", out},
         "--psd: unknown signal 'bitload' (known: heave, act_ext"},
        {{"--psd", "heave"}, "--psd requires --psd-out"},
        {{"--psd", "heave", "--psd-out", out, "--psd-resolution", "0.001"},
         "--psd-resolution 0.001 Hz needs 262144 samples, the metric window has 20000 (allowed >= "
         "0.01220703125 Hz)"},
        {{"--psd", "heave", "--psd-out", out, "--csv", out}, "--csv"},
        {{"--psd", "heave", "--psd-out", out, "--set", "dt_out=1", "--set", "t_win0=145"},
         "--psd: the metric window holds 5 samples, a spectrum needs at least 8"},
    };
    for (const Case& c : cases) {
        const auto r = runCli(with(kRegularWave, c.extra), tmp);
        EXPECT_EQ(r.exitCode, 2) << c.expected;
        EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
        EXPECT_EQ(countNewlines(r.err), 1) << r.err;
    }
}

}  // namespace
}  // namespace heavelab::cli::test
