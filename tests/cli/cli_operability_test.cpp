// `heavelab-cli operability` and `heavelab-cli merge`: the J1 cell reproduces `run --preset J1`
// bit for bit, -j does not change the table, shards (separate processes, also through GNU
// parallel) concatenate and merge to the unsharded file byte for byte, the merge refuses gaps,
// duplicates and mixed studies, the cell summary is the mean and worst of the rows, and bad
// options are one-line errors with exit 2.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <string>

#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace heavelab::cli::test {
namespace {

// 8 short cases: 2 Hs x 2 Tp x 2 seeds, 60 s, metric window [30, 60) s
const std::vector<std::string> kStudy{"operability", "--preset", "J1",        "--hs",   "0.6,1.8",
                                      "--tp",        "8:12:2",   "--seeds",   "2",      "--t-end",
                                      "60",          "--set",    "t_win0=30", "--quiet"};

std::vector<std::string> with(std::vector<std::string> base, std::vector<std::string> more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
}

std::vector<std::string> dataRows(const std::string& csv) {
    std::vector<std::string> rows;
    for (const auto& l : splitLines(csv))
        if (!l.empty() && l[0] != '#' && l.rfind("case,", 0) != 0) rows.push_back(l);
    return rows;
}

std::size_t column(const std::vector<std::string>& header, const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
}

std::string headerLine(const std::string& csv) {
    for (const auto& l : splitLines(csv))
        if (l.rfind("case,", 0) == 0) return l;
    return {};
}

int shell(const std::string& cmd) {
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(CliOperability, J1CellReproducesRunPresetJ1BitForBit) {
    TempDir tmp;
    const auto csv = tmp.path("op.csv");
    const auto r = runCli({"operability", "--preset", "J1", "--hs", "1.2", "--tp", "10", "--seeds",
                           "2", "--out", csv.string()},
                          tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto run = runCli({"run", "--preset", "J1", "--quiet"}, tmp);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const auto json = nlohmann::json::parse(run.out);

    const std::string text = readFile(csv);
    const auto header = splitCsv(headerLine(text));
    const auto rows = dataRows(text);
    ASSERT_EQ(rows.size(), 2u) << text;
    const auto row = splitCsv(rows[0]);
    ASSERT_EQ(row.size(), header.size());
    EXPECT_EQ(row[column(header, "seed")], "1");  // j = 0: J1's own seed
    EXPECT_EQ(splitCsv(rows[1])[column(header, "seed")], "2");
    EXPECT_EQ(row.back(), "");  // no error
    std::size_t compared = 0;
    for (const auto& [name, value] : json.items()) {
        const double fromCsv = std::stod(row[column(header, name)]);
        EXPECT_EQ(fromCsv, value.get<double>()) << name;  // bit for bit
        ++compared;
    }
    EXPECT_EQ(compared, header.size() - 5);  // every metric column (case, hs, tp, seed, error)
    // the other seed is another sea
    EXPECT_NE(splitCsv(rows[1])[column(header, "bit_pp_kN")], row[column(header, "bit_pp_kN")]);
}

TEST(CliOperability, ThreadsDoNotChangeTheTableAndSummaryIsMeanAndWorst) {
    TempDir tmp;
    const auto one = tmp.path("j1.csv");
    const auto three = tmp.path("j3.csv");
    const auto r1 = runCli(
        with(kStudy, {"-j", "1", "--out", one.string(), "--criterion", "bit_pp_kN<=12"}), tmp);
    ASSERT_EQ(r1.exitCode, 0) << r1.err;
    const auto r3 = runCli(
        with(kStudy, {"-j", "3", "--out", three.string(), "--criterion", "bit_pp_kN<=12"}), tmp);
    ASSERT_EQ(r3.exitCode, 0) << r3.err;
    const std::string a = readFile(one);
    EXPECT_EQ(a, readFile(three));
    EXPECT_EQ(r1.out, r3.out);

    // case order: Hs outer, Tp, seed inner; seeds 1, 2
    const auto header = splitCsv(headerLine(a));
    const auto rows = dataRows(a);
    ASSERT_EQ(rows.size(), 8u);
    const char* expect[8][3] = {{"0.6", "8", "1"},  {"0.6", "8", "2"}, {"0.6", "12", "1"},
                                {"0.6", "12", "2"}, {"1.8", "8", "1"}, {"1.8", "8", "2"},
                                {"1.8", "12", "1"}, {"1.8", "12", "2"}};
    const auto pp = column(header, "bit_pp_kN");
    for (std::size_t k = 0; k < 8; ++k) {
        const auto f = splitCsv(rows[k]);
        EXPECT_EQ(f[0], std::to_string(k));
        EXPECT_EQ(f[1], expect[k][0]);
        EXPECT_EQ(f[2], expect[k][1]);
        EXPECT_EQ(f[3], expect[k][2]);
    }
    // each cell's line: mean and worst (max) of its two rows, PASS iff worst <= 12
    for (std::size_t cell = 0; cell < 4; ++cell) {
        const double v0 = std::stod(splitCsv(rows[2 * cell])[pp]);
        const double v1 = std::stod(splitCsv(rows[2 * cell + 1])[pp]);
        char mean[32], worst[32];
        std::snprintf(mean, sizeof mean, "%.4g", (v0 + v1) / 2);
        std::snprintf(worst, sizeof worst, "%.4g", std::max(v0, v1));
        const std::string hs = expect[2 * cell][0], tp = expect[2 * cell][1];
        bool found = false;
        for (const auto& line : splitLines(r1.out)) {
            if (line.rfind(hs + " ", 0) != 0) continue;
            const auto rest = line.substr(hs.size());
            if (rest.find(" " + tp + " ") == std::string::npos) continue;
            found = true;
            EXPECT_NE(line.find(std::string(" ") + mean + " "), std::string::npos) << line;
            EXPECT_NE(line.find(std::string(" ") + worst + " "), std::string::npos) << line;
            EXPECT_NE(line.find(std::max(v0, v1) <= 12 ? "PASS" : "FAIL"), std::string::npos)
                << line;
        }
        EXPECT_TRUE(found) << hs << " " << tp << "\n" << r1.out;
    }
    // a larger sea moves the bit more: every Hs 1.8 cell is above its Hs 0.6 cell
    for (std::size_t k = 0; k < 4; ++k)
        EXPECT_GT(std::stod(splitCsv(rows[k + 4])[pp]), std::stod(splitCsv(rows[k])[pp]));
}

TEST(CliOperability, ShardsConcatenateAndMergeToTheUnshardedFile) {
    TempDir tmp;
    const auto full = tmp.path("full.csv");
    ASSERT_EQ(runCli(with(kStudy, {"--out", full.string()}), tmp).exitCode, 0);
    const std::string unsharded = readFile(full);
    std::vector<std::string> parts, concatenated;
    for (int i = 1; i <= 3; ++i) {
        const auto part = tmp.path("part" + std::to_string(i) + ".csv");
        const auto r = runCli(
            with(kStudy, {"--shard", std::to_string(i) + "/3", "--out", part.string()}), tmp);
        ASSERT_EQ(r.exitCode, 0) << r.err;
        parts.push_back(part.string());
        for (const auto& row : dataRows(readFile(part))) concatenated.push_back(row);
        EXPECT_EQ(headerLine(readFile(part)), headerLine(unsharded));
    }
    EXPECT_EQ(concatenated, dataRows(unsharded));  // blocks [0,2), [2,5), [5,8)
    EXPECT_EQ(dataRows(readFile(parts[0])).size(), 2u);
    EXPECT_EQ(dataRows(readFile(parts[1])).size(), 3u);

    const auto merged = tmp.path("all.csv");
    // given out of order: the merge sorts by case
    const auto m = runCli({"merge", parts[2], parts[0], parts[1], "-o", merged.string()}, tmp);
    ASSERT_EQ(m.exitCode, 0) << m.err;
    EXPECT_EQ(readFile(merged), unsharded);
    const auto r = runCli(with(kStudy, {}), tmp);  // the unsharded summary
    EXPECT_NE(m.out.find(r.out.substr(r.out.find('\n') + 1)), std::string::npos) << m.out;
}

TEST(CliOperability, ShardsThroughGnuParallelMergeToTheUnshardedFile) {
    if (shell("command -v parallel >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel)";
    TempDir tmp;
    const auto full = tmp.path("full.csv");
    ASSERT_EQ(runCli(with(kStudy, {"--out", full.string()}), tmp).exitCode, 0);
    std::string args;
    for (const auto& a : kStudy) args += " '" + a + "'";
    const std::string dir = tmp.dir().string();
    const std::string cmd = "cd '" + dir + "' && parallel --will-cite --halt now,fail=1 -j 2 '" +
                            cliPath() + "'" + args +
                            " --shard {}/4 --out part{}.csv ::: 1 2 3 4 >parallel.log 2>&1 && '" +
                            cliPath() +
                            "' merge part1.csv part2.csv part3.csv part4.csv -o all.csv "
                            ">>parallel.log 2>&1";
    ASSERT_EQ(shell(cmd), 0) << readFile(tmp.path("parallel.log"));
    EXPECT_EQ(readFile(tmp.path("all.csv")), readFile(full));
}

TEST(CliOperability, MergeRefusesGapsDuplicatesAndMixedStudies) {
    TempDir tmp;
    std::vector<std::string> parts;
    for (int i = 1; i <= 3; ++i) {
        const auto part = tmp.path("part" + std::to_string(i) + ".csv");
        ASSERT_EQ(
            runCli(with(kStudy, {"--shard", std::to_string(i) + "/3", "--out", part.string()}), tmp)
                .exitCode,
            0);
        parts.push_back(part.string());
    }
    const auto out = tmp.path("all.csv").string();
    auto expectRefusal = [&](const std::vector<std::string>& args, const std::string& what) {
        const auto r = runCli(args, tmp);
        EXPECT_EQ(r.exitCode, 2) << r.err;
        EXPECT_EQ(countNewlines(r.err), 1) << r.err;
        EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
        EXPECT_FALSE(std::filesystem::exists(out)) << what;
    };
    // gap: shard 2 (cases 2, 3, 4) missing
    expectRefusal({"merge", parts[0], parts[2], "-o", out}, "case 2 of 8 is missing");
    // duplicate: shard 1 twice
    expectRefusal({"merge", parts[0], parts[1], parts[2], parts[0], "-o", out},
                  parts[0] + ": case 0 is a duplicate (also in " + parts[0] + ")");
    // mixed: shard 3 of a study with another criterion, and of another sea
    const auto other = tmp.path("other.csv").string();
    ASSERT_EQ(
        runCli(with(kStudy, {"--shard", "3/3", "--out", other, "--criterion", "bit_pp_kN<=5"}), tmp)
            .exitCode,
        0);
    expectRefusal({"merge", parts[0], parts[1], other, "-o", out}, other + ": study ");
    expectRefusal({"merge", parts[0], parts[1], other, "-o", out}, "(mixed studies)");
    const auto gamma = tmp.path("gamma.csv").string();
    ASSERT_EQ(
        runCli(with(kStudy, {"--shard", "3/3", "--out", gamma, "--set", "gamma=2"}), tmp).exitCode,
        0);
    expectRefusal({"merge", parts[0], parts[1], gamma, "-o", out}, "(mixed studies)");
    // a file that is not a study, and a row edited by hand
    const auto junk = tmp.path("junk.csv");
    writeFile(junk, "a,b\n1,2\n");
    expectRefusal({"merge", parts[0], junk.string(), "-o", out},
                  junk.string() + ": not an operability CSV");
    std::string edited = readFile(parts[1]);
    edited.insert(edited.find("# definition: {") + 15, 1, ' ');  // GCC 12 -Wrestrict on replace()
    const auto tampered = tmp.path("tampered.csv");
    writeFile(tampered, edited);
    expectRefusal({"merge", parts[0], tampered.string(), parts[2], "-o", out},
                  "does not match its definition");
}

TEST(CliOperability, BadOptionsAreOneLineErrorsNamingTheFlagAndRange) {
    TempDir tmp;
    struct Bad {
        std::vector<std::string> args;
        std::string what;
    };
    const std::vector<std::string> base{"operability", "--preset", "J1", "--t-end", "10"};
    const std::vector<Bad> cases{
        {{"--hs", "0:20:3", "--tp", "10"},
         "--hs '0:20:3': value 20 is outside the allowed range [0, 10] m"},
        {{"--hs", "1", "--tp", "1:10:2"},
         "--tp '1:10:2': value 1 is outside the allowed range [3, 30] s"},
        {{"--hs", "1:2:0", "--tp", "10"}, "--hs '1:2:0': n must be a whole number in [1, 10000]"},
        {{"--hs", "1,x", "--tp", "10"}, "--hs '1,x': 'x' is not a number"},
        {{"--hs", "1", "--tp", "10", "--shard", "4/3"},
         "--shard '4/3': expected i/N with 1 <= i <= N"},
        {{"--hs", "1", "--tp", "10", "--shard", "0/3"}, "--shard '0/3'"},
        {{"--hs", "1", "--tp", "10", "--seeds", "0"}, "--seeds 0: must be in [1, 1000000]"},
        {{"--hs", "1", "--tp", "10", "--criterion", "bit_p<=3"},
         "--criterion 'bit_p<=3': unknown KPI 'bit_p' (allowed: bit_mean_kN, bit_pp_kN"},
        {{"--hs", "1", "--tp", "10", "--criterion", "bit_pp_kN<3"},
         "expected KPI<=VALUE or KPI>=VALUE"},
        {{"--hs", "1", "--tp", "10", "-j", "-1"}, "-j -1: must be in [0, 1024]"},
    };
    for (const auto& c : cases) {
        const auto r = runCli(with(base, c.args), tmp);
        EXPECT_EQ(r.exitCode, 2) << c.what << "\n" << r.err;
        EXPECT_EQ(countNewlines(r.err), 1) << r.err;
        EXPECT_NE(r.err.find(c.what), std::string::npos) << r.err;
    }
}

}  // namespace
}  // namespace heavelab::cli::test
