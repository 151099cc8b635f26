// heavelab-cli as a hostile user would drive it: outputs that must not destroy what
// their path names (devices, symlinks, FIFOs, inputs, each other), "-" for stdout, interruption
// (no temporary files left, exit 130/143), bounded messages, bounded metric memory, exact shard
// arithmetic and small refusals (an empty preset id, a sweep axis too long).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_test_util.h"

extern char** environ;

using namespace heavelab::cli::test;
namespace fs = std::filesystem;

namespace {

std::size_t countEntries(const fs::path& dir) {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

bool anyTempFile(const fs::path& dir) {
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
    return false;
}

// Starts heavelab-cli without a shell (so a signal reaches it, not sh); stdout/stderr to files.
pid_t spawnCli(const std::vector<std::string>& args, const TempDir& tmp) {
    std::vector<std::string> all{cliPath()};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_addopen(&fa, 1, tmp.path("spawn.out").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&fa, 2, tmp.path("spawn.err").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, all[0].c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    return rc == 0 ? pid : -1;
}

// Interrupts a long run once its temporary output exists; returns the exit status.
int interruptWhenWriting(const std::vector<std::string>& args, const TempDir& tmp,
                         const fs::path& outDir, int sig) {
    const pid_t pid = spawnCli(args, tmp);
    if (pid < 0) return -100;
    const auto t0 = std::chrono::steady_clock::now();
    while (!anyTempFile(outDir) && std::chrono::steady_clock::now() - t0 < std::chrono::seconds(30))
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // mid-write
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    return -WTERMSIG(status);
}

}  // namespace

// ---- devices, symlinks, FIFOs, "-"
TEST(CliOutputs, DevNullStaysADevice) {
    TempDir tmp;
    const auto r = runCli({"run", "--preset", "A3", "--t-end", "2", "-q", "--csv", "/dev/null",
                           "--metrics", "/dev/null", "--save-scenario", "/dev/null"},
                          tmp);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(CliOutputs, SymlinkIsFollowedAndKept) {
    TempDir tmp;
    fs::create_directories(tmp.path("data"));
    writeFile(tmp.path("data/real.csv"), "old\n");
    fs::create_symlink("data/real.csv", tmp.path("link.csv"));
    const auto r = runCli(
        {"run", "--preset", "A3", "--t-end", "1", "-q", "--csv", tmp.path("link.csv").string()},
        tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_symlink(tmp.path("link.csv")));
    const auto lines = splitLines(readFile(tmp.path("data/real.csv")));
    EXPECT_EQ(lines.size(), 202u);  // header + 201 samples of 0..1 s at 5 ms
    EXPECT_TRUE(lines[0].starts_with("t [s],"));
}

TEST(CliOutputs, FifoIsWrittenNotReplaced) {
    TempDir tmp;
    const auto fifo = tmp.path("pipe.csv");
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    std::string got;
    std::thread reader([&] { got = readFile(fifo); });
    const auto r =
        runCli({"run", "--preset", "A3", "--t-end", "1", "-q", "--csv", fifo.string()}, tmp);
    reader.join();
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(fs::is_fifo(fifo));
    EXPECT_EQ(countNewlines(got), 202);
}

TEST(CliOutputs, DashMeansStandardOutput) {
    TempDir tmp;
    auto r = runCli({"run", "--preset", "A3", "--t-end", "1", "-q", "--csv", "-", "--metrics",
                     tmp.path("m.json").string()},
                    tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(countNewlines(r.out), 202);
    EXPECT_TRUE(r.out.starts_with("t [s],"));
    EXPECT_NE(readFile(tmp.path("m.json")).find("\"bit_mean_kN\""), std::string::npos);
    EXPECT_FALSE(fs::exists(tmp.path("-")));
    r = runCli({"run", "--preset", "A3", "--t-end", "1", "-q", "--metrics", "-"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"bit_mean_kN\""), std::string::npos);
    r = runCli(
        {"sweep", "--preset", "A3", "--t-end", "0.5", "-q", "--param", "k6=1e6,2e6", "--out", "-"},
        tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(countNewlines(r.out), 3);
    EXPECT_FALSE(fs::exists(tmp.path("-")));
}

// ---- outputs against inputs and each other
TEST(CliOutputs, OutputNamingAnInputOrAnotherOutputIsRefused) {
    TempDir tmp;
    const std::string in = tmp.path("in.json").string();
    auto r = runCli({"run", "--preset", "A3", "--t-end", "1", "-q", "--save-scenario", in}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string scenario = readFile(in);
    fs::create_symlink("in.json", tmp.path("alias.json"));

    r = runCli({"run", "--scenario", in, "--csv", in, "-q"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--csv '"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("names the same file as --scenario (an input)"), std::string::npos)
        << r.err;
    r = runCli({"run", "--scenario", in, "--metrics", tmp.path("alias.json").string(), "-q"}, tmp);
    EXPECT_EQ(r.exitCode, 2) << "through a symlink";
    r = runCli({"run", "--scenario", in, "--save-scenario", in, "-q"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    r = runCli({"sweep", "--scenario", in, "--param", "k6=1e6,2e6", "--out", in, "-q"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(readFile(in), scenario) << "the input is untouched";

    const std::string x = tmp.path("x.out").string();
    r = runCli({"run", "--preset", "A3", "--t-end", "1", "-q", "--csv", x, "--metrics", x}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("--metrics '"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(x));
    r = runCli({"run", "--preset", "A3", "--t-end", "1", "-q", "--csv", "-"}, tmp);
    EXPECT_EQ(r.exitCode, 2) << "CSV and metrics would both go to stdout";
    EXPECT_EQ(r.out, "");
}

// ---- interruption
TEST(CliInterrupt, SigintAndSigtermRemoveTemporariesAndKeepTheTarget) {
    for (int sig : {SIGINT, SIGTERM}) {
        TempDir tmp;
        const auto outDir = tmp.path("out");
        fs::create_directories(outDir);
        writeFile(outDir / "long.csv", "previous content\n");
        const int code =
            interruptWhenWriting({"run", "--preset", "A1", "--t-end", "100000", "--set",
                                  "t_win0=99000", "-q", "--csv", (outDir / "long.csv").string()},
                                 tmp, outDir, sig);
        EXPECT_EQ(code, 128 + sig) << readFile(tmp.path("spawn.err"));
        EXPECT_EQ(countEntries(outDir), 1u) << "a temporary file was left";
        EXPECT_EQ(readFile(outDir / "long.csv"), "previous content\n");

        const auto sweepDir = tmp.path("sweep");
        fs::create_directories(sweepDir);
        const int code2 = interruptWhenWriting(
            {"sweep", "--preset", "A1", "--t-end", "100000", "--set", "t_win0=99000", "-q",
             "--param", "k6=1e6,2e6", "-j", "2", "--out", (sweepDir / "grid.csv").string()},
            tmp, sweepDir, sig);
        EXPECT_EQ(code2, 128 + sig) << readFile(tmp.path("spawn.err"));
        EXPECT_EQ(countEntries(sweepDir), 0u) << "a temporary file was left";
    }
}

// ---- long and control-character text in messages
TEST(CliMessages, HugeKeysAndValuesGiveOneShortLine) {
    TempDir tmp;
    const std::string key(100000, 'k');  // one argv string may hold 128 kB
    auto r = runCli({"run", "--preset", "A3", "--set", key + "=1"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(countNewlines(r.err), 1) << r.err.substr(0, 300);
    EXPECT_LT(r.err.size(), 400u);
    EXPECT_NE(r.err.find("\xE2\x80\xA6"), std::string::npos);
    r = runCli({"run", "--preset", "A3", "--set", "k6=" + std::string(100000, '7') + "x"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_LT(r.err.size(), 400u);
    r = runCli({"run", "--preset", "A3", "--set", "a\x1b[31m\nb=1"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("a\\x1b[31m\\nb"), std::string::npos) << r.err;
    EXPECT_EQ(countNewlines(r.err), 1);

    // 10 MB key in a scenario file
    writeFile(tmp.path("big.json"),
              "{\"schema_version\": 1, \"model\": {\"" + std::string(10 << 20, 'q') + "\": 1}}");
    const auto t0 = std::chrono::steady_clock::now();
    r = runCli({"run", "--scenario", tmp.path("big.json").string()}, tmp);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("larger than 4 MiB"), std::string::npos) << r.err.substr(0, 300);
    writeFile(tmp.path("key.json"),
              "{\"schema_version\": 1, \"model\": {\"" + std::string(1 << 20, 'q') + "\": 1}}");
    r = runCli({"run", "--scenario", tmp.path("key.json").string()}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_LT(r.err.size(), 400u);
    EXPECT_NE(r.err.find("unknown parameter \"model.qqq"), std::string::npos)
        << r.err.substr(0, 300);
}

// ---- scenario files and small refusals
TEST(CliScenarioInput, DeepDuplicateTrailingAndHugeInputsExit2WithOneLine) {
    TempDir tmp;
    writeFile(tmp.path("deep.json"),
              "{\"schema_version\": " + std::string(70000, '[') + std::string(70000, ']') + "}");
    writeFile(tmp.path("dup.json"),
              R"({"schema_version": 1, "model": {"k6": 1e6}, "model": {"k6": 2e6}})");
    writeFile(tmp.path("ver.json"), R"({"schema_version": 1, "schema_version": 1})");
    writeFile(tmp.path("nul.json"), std::string("{\"schema_version\": 1}\0tail", 27));
    const std::vector<std::pair<std::string, std::string>> cases{
        {tmp.path("deep.json").string(), "nested deeper than 32 levels"},
        {tmp.path("dup.json").string(), "duplicate key \"model\""},
        {tmp.path("ver.json").string(), "duplicate key \"schema_version\""},
        {tmp.path("nul.json").string(), "NUL byte"},
        {"/dev/zero", "larger than 4 MiB"}};
    for (const auto& [file, what] : cases) {
        const auto r = runCli({"run", "--scenario", file, "-q"}, tmp);
        EXPECT_EQ(r.exitCode, 2) << file;
        EXPECT_EQ(countNewlines(r.err), 1) << r.err;
        EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    }
    auto r = runCli({"run", "--preset", ""}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("empty preset id (available: P0, A1"), std::string::npos) << r.err;
    r = runCli({"sweep", "--preset", "A3", "--param", "k6=1e6:2e6:20000000"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_NE(r.err.find("at most 10000000"), std::string::npos) << r.err;
}

// ---- memory of the metrics
TEST(CliMetrics, WindowTooLongIsRefusedNamingTheKeysAndFailedSweepsExitNonZero) {
    TempDir tmp;
    auto r = runCli({"run", "--preset", "A3", "--t-end", "1e6", "--set", "dt_out=1e-4", "-q"}, tmp);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
    for (const char* k : {"t_win0", "t_end", "dt_out"})
        EXPECT_NE(r.err.find(k), std::string::npos) << r.err;
    r = runCli({"sweep", "--preset", "A3", "--t-end", "1e6", "--set", "dt_out=1e-4", "-q",
                "--param", "k6=1e6,2e6"},
               tmp);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("2 of 2 cases failed"), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("bad_alloc"), std::string::npos) << r.out;
}

// ---- empty metric window
TEST(CliMetrics, EmptyWindowGivesNullMetricsAndAWarningNamingTWin0) {
    TempDir tmp;
    const auto r =
        runCli({"run", "--preset", "A3", "--t-end", "0.5", "--set", "dt_out=0.5", "-q"}, tmp);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("\"bit_mean_kN\": null"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("0.0"), std::string::npos) << r.out;
    EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("t_win0"), std::string::npos) << r.err;
}

// ---- shard arithmetic
TEST(CliSweepShards, ExtremeShardIndicesAreExact) {
    TempDir tmp;
    // 3 cases: 3 * i overflowed 64 bits for i near 2^63, so the last slice came out empty
    const std::string big = "9223372036854775807";
    auto r = runCli({"sweep", "--preset", "A3", "--t-end", "0.5", "-q", "--param", "k6=1e6,2e6,3e6",
                     "--shard", big + "/" + big},
                    tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    // after the 4 identity lines and the column line: the last of N slices holds the last case
    auto lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), 6u) << r.out;
    EXPECT_EQ(lines[3], "# shard: " + big + "/" + big + ", cases [2, 3) of 3");
    lines.erase(lines.begin(), lines.begin() + 5);
    EXPECT_TRUE(lines[0].starts_with("2,3e+06,")) << lines[0];
    // i = ceil(2N/3): floor(3 (i-1) / N) = 1, floor(3 i / N) = 2, so exactly case 1
    r = runCli({"sweep", "--preset", "A3", "--t-end", "0.5", "-q", "--param", "k6=1e6,2e6,3e6",
                "--shard", "6148914691236517205/" + big},
               tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), 6u) << r.out;
    lines.erase(lines.begin(), lines.begin() + 5);
    EXPECT_TRUE(lines[0].starts_with("1,2e+06,")) << lines[0];
}
