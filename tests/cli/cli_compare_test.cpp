// `heavelab-cli compare`: every lane is an independent run on lane A's sea, and its
// metrics are exactly those of `heavelab-cli run` of the same configuration on that sea.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace heavelab::cli::test {
namespace {

using nlohmann::json;

json runMetrics(const std::vector<std::string>& args, const TempDir& tmp) {
    const auto r = runCli(args, tmp);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return json::parse(r.out);
}

TEST(CliCompare, LaneMetricsEqualSingleRunsExactlyAndDifferencesAreAgainstA) {
    TempDir tmp;
    const auto r = runCli(
        {"compare", "--preset", "A3", "--with", "I1", "--with", "J1", "--t-end", "40", "--json"},
        tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = json::parse(r.out);
    ASSERT_EQ(j["lanes"].size(), 3u);
    EXPECT_EQ(j["lanes"][0]["lane"], "A");
    EXPECT_EQ(j["lanes"][0]["id"], "A3");
    EXPECT_EQ(j["lanes"][1]["id"], "I1");
    EXPECT_EQ(j["sea"]["heave_type"], "regular");
    EXPECT_EQ(j["t_end"].get<double>(), 40.0);

    // same configuration, same sea, single run: bit-for-bit the same numbers
    const json a3 = runMetrics({"run", "--preset", "A3", "--t-end", "40", "-q"}, tmp);
    const json i1 = runMetrics({"run", "--preset", "I1", "--t-end", "40", "-q"}, tmp);
    EXPECT_EQ(j["lanes"][0]["metrics"], a3);
    EXPECT_EQ(j["lanes"][1]["metrics"], i1);
    // J1 is A1 in a JONSWAP sea; on A3's regular sea it is exactly A1
    const json a1 = runMetrics({"run", "--preset", "A1", "--t-end", "40", "-q"}, tmp);
    EXPECT_EQ(j["lanes"][2]["metrics"], a1);
    EXPECT_NE(r.err.find("lane C (J1) runs on lane A's sea"), std::string::npos) << r.err;

    ASSERT_EQ(j["differences"].size(), 2u);
    const auto& d = j["differences"][0];
    EXPECT_EQ(d["id"], "I1");
    EXPECT_EQ(d["vs"], "A3");
    for (const auto& [name, v] : d["metrics"].items())
        EXPECT_EQ(v.get<double>(), i1[name].get<double>() - a3[name].get<double>()) << name;
    EXPECT_FALSE(d["metrics"].contains("sub_z_mean_m"));  // A has no sub
    // the paper's claim, as a difference: the sub cuts the bit-load p-p
    EXPECT_LT(d["metrics"]["bit_pp_kN"].get<double>(), -0.8 * a3["bit_pp_kN"].get<double>());
}

TEST(CliCompare, TextTableAndSetAppliesToLaneA) {
    TempDir tmp;
    auto r = runCli(
        {"compare", "--preset", "A3", "--set", "k6=1.2e6", "--with", "A1", "--t-end", "20"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("metric"), std::string::npos);
    EXPECT_NE(r.out.find("B - A"), std::string::npos);
    // A3 with k6 = 1.2e6 is A1: every difference is exactly zero
    const auto lines = splitLines(r.out);
    int rows = 0;
    for (const auto& l : lines)
        if (l.starts_with("bit_") || l.starts_with("rope_")) {
            ++rows;
            EXPECT_EQ(l.substr(l.find_last_of(' ') + 1), "0") << l;
        }
    EXPECT_GE(rows, 8);
}

TEST(CliCompare, BadLaneExitsTwoNamingIt) {
    TempDir tmp;
    auto r = runCli({"compare", "--preset", "A3", "--with", "Z9"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--with 'Z9': neither a preset id"), std::string::npos) << r.err;
    r = runCli({"compare", "--preset", "A3"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--with"), std::string::npos) << r.err;
    const auto bad = tmp.path("bad.json");
    writeFile(bad, "{\"schema_version\": 1, \"model\": {\"k6\": -5}}");
    r = runCli({"compare", "--preset", "A3", "--with", bad.string()}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("k6"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace heavelab::cli::test
