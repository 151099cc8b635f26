// `heavelab-cli sweep --shard` and `merge` (studies beyond one machine): a shard opens with
// the study identity (magic line, FNV-1a 64 study id of the definition line, shard line); shards
// run through GNU parallel merge to the unsharded table byte for byte; merge refuses gaps,
// duplicates, other sweeps, operability shards and edited definitions with one line and exit 2.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <sys/wait.h>

#include "cli_test_util.h"

namespace heavelab::cli::test {
namespace {

// 6 short cases of A1 (20 s, window [10, 20) s): k6 outer (3 values), heave_amp inner (2)
const std::vector<std::string> kSweep{"sweep",
                                      "--preset",
                                      "A1",
                                      "--param",
                                      "k6=3.6e5:3.6e6:3:log",
                                      "--param",
                                      "heave_amp=0.3,0.6",
                                      "--t-end",
                                      "20",
                                      "--set",
                                      "t_win0=10",
                                      "-q"};

std::vector<std::string> with(std::vector<std::string> base, std::vector<std::string> more) {
    base.insert(base.end(), more.begin(), more.end());
    return base;
}

int shell(const std::string& cmd) {
    const int status = std::system(cmd.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// FNV-1a 64 written out here, independently of the model's (study_file.h gives the constants)
std::string fnv(const std::string& s) {
    std::uint64_t h = 14695981039346656037ULL;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

TEST(CliSweepShard, ShardOpensWithTheStudyIdentity) {
    TempDir tmp;
    const auto r = runCli(with(kSweep, {"--shard", "2/4"}), tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), 5u + 2u) << r.out;  // cases [1, 3): floor(6/4) = 1, floor(12/4) = 3
    EXPECT_EQ(lines[0], "# heavelab-cli sweep 1");
    ASSERT_TRUE(lines[1].starts_with("# study: "));
    ASSERT_TRUE(lines[2].starts_with("# definition: {"));
    EXPECT_EQ(lines[1].substr(9), fnv(lines[2].substr(14)));
    EXPECT_NE(lines[2].find("\"axes\":[{\"key\":\"k6\",\"values\":[\"360000\","), std::string::npos)
        << lines[2];
    EXPECT_EQ(lines[3], "# shard: 2/4, cases [1, 3) of 6");
    EXPECT_TRUE(lines[4].starts_with("case,k6,heave_amp,bit_mean_kN,")) << lines[4];
    EXPECT_TRUE(lines[5].starts_with("1,360000,0.6,")) << lines[5];
    EXPECT_TRUE(lines[6].starts_with("2,1138419.")) << lines[6];

    // the definition holds values as the table writes them: 3.6e5 and 360000 are one study
    const auto a = runCli(
        {"sweep", "--preset", "A1", "--param", "k6=3.6e5", "--t-end", "1", "-q", "--shard", "1/1"},
        tmp);
    const auto b = runCli(
        {"sweep", "--preset", "A1", "--param", "k6=360000", "--t-end", "1", "-q", "--shard", "1/1"},
        tmp);
    ASSERT_EQ(a.exitCode, 0) << a.err;
    ASSERT_EQ(b.exitCode, 0) << b.err;
    EXPECT_EQ(splitLines(a.out)[1], splitLines(b.out)[1]);
    // another t_end is another study
    const auto c = runCli(
        {"sweep", "--preset", "A1", "--param", "k6=360000", "--t-end", "2", "-q", "--shard", "1/1"},
        tmp);
    ASSERT_EQ(c.exitCode, 0) << c.err;
    EXPECT_NE(splitLines(a.out)[1], splitLines(c.out)[1]);
}

TEST(CliSweepShard, ShardsThroughGnuParallelMergeToTheUnshardedTable) {
    if (shell("command -v parallel >/dev/null 2>&1") != 0)
        GTEST_SKIP() << "GNU parallel is not installed (Debian package parallel)";
    TempDir tmp;
    const auto full = tmp.path("full.csv");
    ASSERT_EQ(runCli(with(kSweep, {"--out", full.string()}), tmp).exitCode, 0);
    const std::string unsharded = readFile(full);
    ASSERT_EQ(splitLines(unsharded).size(), 7u) << unsharded;  // header and 6 rows, no '#'
    // built by appending ("x" + str trips GCC 12's -Wrestrict false positive)
    std::string args;
    for (const auto& a : kSweep) args.append(" '").append(a).append("'");
    std::string cli("'");
    cli.append(cliPath()).append("'");
    // 4 shards, 2 at a time, 1 thread each; shard 4 first so completion order is not case order
    std::string cmd("cd '");
    cmd.append(tmp.dir().string()).append("' && parallel --will-cite --halt now,fail=1 -j 2 ");
    cmd.append(cli).append(args).append(" -j 1 --shard {}/4 --out part{}.csv ::: 4 3 2 1");
    cmd.append(" >parallel.log 2>&1 && ").append(cli);
    cmd.append(" merge part*.csv -o all.csv >>parallel.log 2>&1");
    ASSERT_EQ(shell(cmd), 0) << readFile(tmp.path("parallel.log"));
    EXPECT_EQ(readFile(tmp.path("all.csv")), unsharded);
    EXPECT_NE(readFile(tmp.path("parallel.log")).find("Merged 4 files, 6 cases of sweep "),
              std::string::npos)
        << readFile(tmp.path("parallel.log"));
}

TEST(CliSweepShard, MergeRefusesGapsDuplicatesAndMixedStudies) {
    TempDir tmp;
    std::vector<std::string> parts;
    for (int i = 1; i <= 3; ++i) {
        const auto part = tmp.path("part" + std::to_string(i) + ".csv");
        ASSERT_EQ(
            runCli(with(kSweep, {"--shard", std::to_string(i) + "/3", "--out", part.string()}), tmp)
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
    // the three parts together are the study
    const auto ok = runCli({"merge", parts[0], parts[1], parts[2], "-o", out}, tmp);
    ASSERT_EQ(ok.exitCode, 0) << ok.err;
    std::filesystem::remove(out);
    // gap: shard 2 (cases 2, 3) missing
    expectRefusal({"merge", parts[0], parts[2], "-o", out}, "case 2 of 6 is missing");
    // duplicate
    expectRefusal({"merge", parts[0], parts[1], parts[1], parts[2], "-o", out},
                  parts[1] + ": case 2 is a duplicate (also in " + parts[1] + ")");
    // another sweep (other heave amplitudes): same shape, other study
    const auto other = tmp.path("other.csv").string();
    ASSERT_EQ(runCli({"sweep", "--preset", "A1", "--param", "k6=3.6e5:3.6e6:3:log", "--param",
                      "heave_amp=0.3,0.7", "--t-end", "20", "--set", "t_win0=10", "-q", "--shard",
                      "3/3", "--out", other},
                     tmp)
                  .exitCode,
              0);
    expectRefusal({"merge", parts[0], parts[1], other, "-o", out}, other + ": study ");
    expectRefusal({"merge", parts[0], parts[1], other, "-o", out}, "(mixed studies)");
    // an operability shard among sweep shards, either way round
    const auto op = tmp.path("op.csv").string();
    ASSERT_EQ(runCli({"operability", "--preset", "J1", "--hs", "1", "--tp", "10", "--t-end", "2",
                      "-q", "--out", op},
                     tmp)
                  .exitCode,
              0);
    expectRefusal(
        {"merge", parts[0], op, "-o", out},
        op + ": an operability shard, but " + parts[0] + " is a sweep shard (mixed studies)");
    expectRefusal(
        {"merge", op, parts[0], "-o", out},
        parts[0] + ": a sweep shard, but " + op + " is an operability shard (mixed studies)");
    // an unsharded sweep table has no identity: not mergeable
    const auto plain = tmp.path("plain.csv").string();
    ASSERT_EQ(runCli(with(kSweep, {"--out", plain}), tmp).exitCode, 0);
    expectRefusal({"merge", parts[0], plain, "-o", out}, plain + ": not an operability CSV");
    // an edited definition
    std::string edited = readFile(parts[1]);
    edited.insert(edited.find("# definition: {") + 15, 1, ' ');
    const auto tampered = tmp.path("tampered.csv");
    writeFile(tampered, edited);
    expectRefusal({"merge", parts[0], tampered.string(), parts[2], "-o", out},
                  "does not match its definition");
}

}  // namespace
}  // namespace heavelab::cli::test
