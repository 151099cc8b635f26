// `heavelab-cli run --score [--score-out FILE]`: headless assessment of an exercise.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "model/io/scenario.h"
#include "model/training/scoring.h"

namespace heavelab::cli::test {
namespace {

using nlohmann::ordered_json;

const std::string kEx1 = std::string(HEAVELAB_EXERCISE_DIR) + "/EX1.json";

TEST(CliScore, ExerciseScoreOnStdoutIsTheModelsScore) {
    TempDir tmp;
    const auto r = runCli({"run", "--scenario", kEx1, "--score", "-q"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = ordered_json::parse(r.out);
    std::vector<std::string> keys;
    for (const auto& [k, v] : j.items()) keys.push_back(k);
    EXPECT_EQ(keys, (std::vector<std::string>{"score", "rules"}));
    const Scenario sc = loadScenarioFile(kEx1);
    const ScoreReport expect = scoreRun(sc.params, sc.events, *sc.scoring);
    EXPECT_EQ(r.out, scoreReportToJson(expect));  // same code, same run: the same text
    ASSERT_EQ(j["rules"].size(), 6u);
    EXPECT_EQ(j["rules"][0]["name"], "wob_band");
    EXPECT_EQ(j["rules"][5]["name"], "reaction: actuator failure");
    EXPECT_TRUE(j["rules"][5]["value"].is_null());  // nobody reacted
    const double score = j["score"].get<double>();
    EXPECT_GT(score, 0.0);
    EXPECT_LT(score, 100.0);
}

TEST(CliScore, ScoreOutWritesTheFileAndKeepsMetricsOnStdout) {
    TempDir tmp;
    const auto out = tmp.path("score.json");
    const auto r =
        runCli({"run", "--preset", "A1", "--t-end", "40", "--score-out", out.string(), "-q"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto metrics = ordered_json::parse(r.out);
    EXPECT_TRUE(metrics.contains("bit_mean_kN"));
    const auto j = ordered_json::parse(readFile(out));
    // no scoring section: the five default rules, A1 holds the bit within +-10 kN all the time
    ASSERT_EQ(j["rules"].size(), 5u);
    EXPECT_EQ(j["rules"][0]["value"].get<double>(), 1.0);
    EXPECT_EQ(j["score"].get<double>(), 100.0);
    // the same output path twice is refused
    const auto bad = runCli({"run", "--preset", "A1", "--t-end", "1", "--score-out", out.string(),
                             "--csv", out.string()},
                            tmp);
    EXPECT_NE(bad.exitCode, 0);
    EXPECT_NE(bad.err.find("--score-out"), std::string::npos) << bad.err;
}

TEST(CliScore, ScoringSectionErrorNamesTheKey) {
    TempDir tmp;
    const auto f = tmp.path("bad.json");
    writeFile(
        f,
        R"({"schema_version": 2, "t_end": 10, "scoring": {"rules": {"wob_band": {"wieght": 1}}}})");
    const auto r = runCli({"run", "--scenario", f.string(), "--score"}, tmp);
    EXPECT_NE(r.exitCode, 0);
    EXPECT_NE(r.err.find("scoring.rules.wob_band.wieght"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace heavelab::cli::test
