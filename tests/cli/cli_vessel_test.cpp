// `heavelab-cli run --set vessel=... --set vessel_rao=PATH --set heave_type=file
// --set heave_file=PATH`: the keys work from the command line, a saved scenario names them, a
// bad file is one line naming the file's line, and a RAO table narrower than the sea warns.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace heavelab::cli::test {
namespace {

using nlohmann::json;

TEST(CliVessel, BuiltInVesselChangesTheRunAndIsSavedInTheHeaveSection) {
    TempDir tmp;
    const auto saved = tmp.path("semi.json");
    const auto bare = runCli({"run", "--preset", "A3", "--t-end", "90", "--set", "t_win0=40"}, tmp);
    const auto semi = runCli({"run", "--preset", "A3", "--t-end", "90", "--set", "t_win0=40",
                              "--set", "vessel=semisub",
                              "--save-scenario", saved.string()},
                             tmp);
    ASSERT_EQ(bare.exitCode, 0) << bare.err;
    ASSERT_EQ(semi.exitCode, 0) << semi.err;
    // the semisub's table covers the 10 s wave: no warning
    EXPECT_EQ(semi.err.find("warning"), std::string::npos) << semi.err;
    // the semisub heaves |H(10 s)| = 0.129 of the wave: far less compensator stroke
    const double a = json::parse(bare.out)["stroke_pp_m"].get<double>();
    const double b = json::parse(semi.out)["stroke_pp_m"].get<double>();
    EXPECT_NEAR(b / a, 0.129, 0.02);
    EXPECT_EQ(json::parse(readFile(saved))["heave"]["vessel"], "semisub");
}

TEST(CliVessel, RaoAndHeaveFilesFromSetWithOneLineRefusals) {
    TempDir tmp;
    const auto rao = tmp.path("rao.csv");
    writeFile(rao, "period_s,amplitude_m_per_m,phase_deg\n9,0.5,0\n10,0.5,0\n11,0.5,0\n");
    const auto r = runCli({"run", "--preset", "J1", "--t-end", "20", "--set", "vessel=file",
                           "--set", "vessel_rao=" + rao.string()},
                          tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("heavelab-cli: warning: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("outside the vessel RAO's periods 9-11 s"), std::string::npos) << r.err;

    const auto bad = tmp.path("mru.csv");
    writeFile(bad, "t_s,heave_m\n0,0\n0.1,0.1\n0.1,0.2\n0.3,0\n");
    const auto e = runCli({"run", "--preset", "A3", "--set", "heave_type=file", "--set",
                           "heave_file=" + bad.string()},
                          tmp);
    EXPECT_EQ(e.exitCode, 2);
    EXPECT_EQ(countNewlines(e.err), 1) << e.err;
    EXPECT_NE(e.err.find("mru.csv: line 4: t_s = 0.1 does not increase"), std::string::npos) << e.err;

    const auto missing = runCli({"run", "--preset", "A3", "--set", "vessel=file"}, tmp);
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_NE(missing.err.find("needs 'vessel_rao'"), std::string::npos) << missing.err;
}

TEST(CliVessel, MeasuredHeaveFileRunsAndTEndMustFitIt) {
    TempDir tmp;
    const auto mru = tmp.path("mru.csv");
    std::string text = "t_s,heave_m\n";
    char line[80];
    for (int i = 0; i <= 400; ++i) {
        std::snprintf(line, sizeof line, "%.1f,%.9f\n", i * 0.1, 0.6 * std::sin(0.2 * 3.14159265358979 * i * 0.1));
        text += line;
    }
    writeFile(mru, text);
    const auto ok = runCli({"run", "--preset", "A3", "--t-end", "40", "--set", "t_win0=10", "--set",
                            "heave_type=file", "--set", "heave_file=" + mru.string()},
                           tmp);
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    EXPECT_GT(json::parse(ok.out)["bit_pp_kN"].get<double>(), 0.0);
    const auto late = runCli({"run", "--preset", "A3", "--t-end", "41", "--set", "t_win0=10",
                              "--set", "heave_type=file", "--set", "heave_file=" + mru.string()},
                             tmp);
    EXPECT_EQ(late.exitCode, 2);
    EXPECT_NE(late.err.find("'t_end' = 41 s is beyond the heave file's last time, 40 s"),
              std::string::npos)
        << late.err;
}

}  // namespace
}  // namespace heavelab::cli::test
