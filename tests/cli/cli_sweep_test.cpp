// `heavelab-cli sweep`: row order, metric columns, physics trend, shards (identity header,
// merge, GNU parallel, refusals) and failing cases.
#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace heavelab::cli::test {
namespace {

// A1 over the paper's three formations, kept short: 60 s, metric window [30, 60) s.
const std::vector<std::string> kK6Sweep{"sweep", "--preset", "A1", "--param",
                                        "k6=3.6e5,1.2e6,3.6e6", "--t-end", "60",
                                        "--set", "t_win0=30"};

std::vector<std::string> with(std::vector<std::string> base, std::vector<std::string> more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

TEST(CliSweep, FormationSweepRowsInOrderAndShardsMergeToTheTable) {
    TempDir tmp;
    const auto full = tmp.path("full.csv");
    auto r = runCli(with(kK6Sweep, {"--jobs", "2", "--out", full.string()}), tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.err.find("[3/3] k6="), std::string::npos) << r.err;  // progress lines

    const std::string table = readFile(full);
    const auto lines = splitLines(table);
    ASSERT_EQ(lines.size(), 4u) << table;
    const auto header = splitCsv(lines[0]);
    std::vector<std::string> expected{"case", "k6"};
    for (const auto& n : specMetricNames(true)) expected.push_back(n);
    expected.push_back("status");
    EXPECT_EQ(header, expected);

    const auto pp = column(header, "bit_pp_kN");
    const auto mean = column(header, "bit_mean_kN");
    const std::vector<double> k6{3.6e5, 1.2e6, 3.6e6};
    double lastPp = -1;
    for (std::size_t i = 0; i < 3; ++i) {
        const auto row = splitCsv(lines[i + 1]);
        ASSERT_EQ(row.size(), header.size()) << lines[i + 1];
        EXPECT_EQ(row[0], std::to_string(i));
        EXPECT_EQ(std::stod(row[1]), k6[i]);
        EXPECT_EQ(row.back(), "ok");
        EXPECT_TRUE(row[column(header, "sub_z_pp_mm")].empty());  // no sub in A1
        EXPECT_NEAR(std::stod(row[mean]), 60.0, 0.5);
        // softer formation, smaller bit-load variation (a preset behaviour)
        const double v = std::stod(row[pp]);
        EXPECT_GT(v, lastPp) << "bit_pp_kN not increasing with k6 at case " << i;
        lastPp = v;
    }

    // two shards (one on stdout, one to a file, with different job counts): each opens with
    // the study identity, their data rows concatenate to the table's, and merge joins them into
    // the unsharded table byte for byte
    r = runCli(with(kK6Sweep, {"--shard", "1/2", "--quiet"}), tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const auto s1 = tmp.path("s1.csv");
    writeFile(s1, r.out);
    const auto s2 = tmp.path("s2.csv");
    r = runCli(with(kK6Sweep, {"--shard", "2/2", "--jobs", "1", "-q", "--out", s2.string()}),
               tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto a = splitLines(readFile(s1));
    const auto b = splitLines(readFile(s2));
    ASSERT_EQ(a.size(), 6u);  // 4 identity lines, the column line, case 0
    ASSERT_EQ(b.size(), 7u);  // ..., cases 1 and 2
    EXPECT_EQ(a[0], "# heavelab-cli sweep 1");
    EXPECT_EQ(a[1], b[1]);  // same study id
    EXPECT_EQ(a[3], "# shard: 1/2, cases [0, 1) of 3");
    EXPECT_EQ(b[3], "# shard: 2/2, cases [1, 3) of 3");
    EXPECT_EQ(a[4], lines[0]);
    EXPECT_EQ(b[4], lines[0]);
    EXPECT_EQ((std::vector<std::string>{a[5], b[5], b[6]}),
              (std::vector<std::string>{lines[1], lines[2], lines[3]}));
    const auto merged = tmp.path("merged.csv");
    r = runCli({"merge", s2.string(), s1.string(), "-o", merged.string()}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(readFile(merged), table);
    EXPECT_NE(r.out.find("3 cases of sweep"), std::string::npos) << r.out;
}

TEST(CliSweep, RowEqualsTheMetricsOfTheSameRun) {
    TempDir tmp;
    auto r = runCli({"sweep", "--preset", "A1", "--param", "k6=1.2e6", "--t-end", "30", "-q"},
                    tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), 2u);
    const auto header = splitCsv(lines[0]);
    const auto row = splitCsv(lines[1]);
    r = runCli({"run", "--preset", "A1", "--set", "k6=1.2e6", "--t-end", "30", "-q"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto m = nlohmann::json::parse(r.out);
    // both print shortest round-trip numbers, so equality is exact
    for (const auto& name : specMetricNames(false))
        EXPECT_EQ(std::stod(row[column(header, name)]), m[name].get<double>()) << name;
}

TEST(CliSweep, FailingCaseIsReportedAndDoesNotStopTheSweep) {
    TempDir tmp;
    const auto r = runCli({"sweep", "--preset", "A1", "--param", "W_bit=60000,800000,30000",
                           "--t-end", "1", "-q"},
                          tmp);
    // the table is complete, but the exit code says a case failed
    ASSERT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("1 of 3 cases failed"), std::string::npos) << r.err;
    const auto lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), 4u) << r.out;
    EXPECT_TRUE(lines[1].ends_with(",ok"));
    EXPECT_TRUE(lines[3].ends_with(",ok"));
    EXPECT_TRUE(lines[2].starts_with("1,8e+05,,")) << lines[2];  // metric cells empty
    EXPECT_NE(lines[2].find(",\"cannot balance"), std::string::npos) << lines[2];
    EXPECT_TRUE(lines[2].ends_with("\"")) << lines[2];
}

TEST(CliSweep, TwoParameterGridIsRowMajorWithGlobalIndicesPerShard) {
    TempDir tmp;
    // 2 x 3 grid, header forced on shard 2 of 3; tiny runs, only the layout is checked
    const auto r = runCli({"sweep", "--preset", "A1", "--param", "k6=1e6:2e6:2",
                           "--param", "heave_amp=0.1:1:3:log", "--t-end", "0.5", "-q",
                           "--shard", "2/3", "--header"},
                          tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), 7u) << r.out;  // 4 identity lines first
    EXPECT_EQ(lines[3], "# shard: 2/3, cases [2, 4) of 6");
    lines.erase(lines.begin(), lines.begin() + 4);
    EXPECT_TRUE(lines[0].starts_with("case,k6,heave_amp,bit_mean_kN,")) << lines[0];
    const auto a = splitCsv(lines[1]);
    const auto b = splitCsv(lines[2]);
    EXPECT_EQ(a[0], "2");
    // shortest round-trip text, so 1e6 is written "1e+06"
    EXPECT_EQ(a[1], "1e+06");
    EXPECT_EQ(a[2], "1");
    EXPECT_EQ(b[0], "3");
    EXPECT_EQ(b[1], "2e+06");
    EXPECT_EQ(b[2], "0.1");
}

TEST(CliSweep, BadSweepOptionsAreRejectedBeforeRunning) {
    TempDir tmp;
    const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
        {{"--param", "k6=1:2"}, "a:b:n"},
        {{"--param", "k6=-1,1e6"}, "'k6' = -1"},
        {{"--param", "k6=1e6:2e6:0"}, "at least 1"},
        {{"--param", "k6=0:1e6:3:log"}, "positive"},
        {{"--param", "nosuch=1,2"}, "nosuch"},
        {{"--param", "k6=1e6", "--param", "k6=2e6"}, "twice"},
        {{"--param", "k6=1e6", "--shard", "3/2"}, "--shard '3/2'"},
        {{"--param", "k6=1e6", "--shard", "0/2"}, "1 <= i <= N"},
        {{"--param", "k6=1e6", "--shard", "x"}, "i/N"},
        {{"--param", "k6=1e6", "--jobs", "0"}, "--jobs"},
    };
    for (const auto& [extra, mention] : cases) {
        const auto r = runCli(with({"sweep", "--preset", "A1", "--t-end", "1"}, extra), tmp);
        EXPECT_EQ(r.exitCode, 2) << mention << ": " << r.err;
        EXPECT_NE(r.err.find(mention), std::string::npos) << r.err;
        EXPECT_TRUE(r.out.empty()) << r.out;
    }
}

}  // namespace
}  // namespace heavelab::cli::test
