// `heavelab-cli sweep` streams its cases: the largest sweeps allowed (kMaxSweepCases = 10^7
// cases, on one axis or on two) hold neither their value texts nor their rows, so the peak
// resident memory when the first row is out is that of one case, not ~90 B per case; and the
// value texts made on demand are those the tables have always had.
#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <csignal>
#include <fstream>
#include <string>
#include <vector>

#include "cli_test_util.h"

extern char** environ;

namespace heavelab::cli::test {
namespace {

struct FirstRow {
    std::string text;   // the column line and the first row
    long peakKiB = -1;  // VmHWM when the first row had been written
};

long peakResidentKiB(pid_t pid) {
    std::ifstream status("/proc/" + std::to_string(pid) + "/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("VmHWM:", 0) == 0) return std::stol(line.substr(6));
    return -1;
}

// Starts heavelab-cli with stdout on a pipe, reads the column line and the first row, reads the
// process's peak RSS, then stops it. Always the release CLI, also in the sanitizer stage
// ($HEAVELAB_CLI): the bound is on the program users run, and ASan's shadow memory would swamp it.
FirstRow firstRow(const std::vector<std::string>& args) {
    std::vector<std::string> all{HEAVELAB_CLI_PATH};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    int fds[2];
    if (pipe(fds) != 0) return {};
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    pid_t pid = -1;
    const int rc = posix_spawn(&pid, all[0].c_str(), &fa, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&fa);
    close(fds[1]);
    FirstRow r;
    if (rc != 0) {
        close(fds[0]);
        return r;
    }
    char buf[4096];
    while (countNewlines(r.text) < 2) {
        const ssize_t n = read(fds[0], buf, sizeof buf);
        if (n <= 0) break;
        r.text.append(buf, static_cast<std::size_t>(n));
    }
    r.peakKiB = peakResidentKiB(pid);
    kill(pid, SIGTERM);
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    return r;
}

// Far below the ~870 MB a 10^7-value axis took with its value texts held; above a process's
// few MB plus the runner's one byte per case.
constexpr long kPeakBoundKiB = 48 * 1024;

TEST(CliSweepStream, TenMillionCasesOnOneAxisStartWithoutHoldingTheirValues) {
    const auto r = firstRow({"sweep", "--preset", "A3", "--t-end", "0.5", "-q", "-j", "2",
                             "--param", "k6=1e6:2e6:10000000"});
    const auto lines = splitLines(r.text);
    ASSERT_GE(lines.size(), 2u) << r.text;
    EXPECT_TRUE(lines[0].starts_with("case,k6,")) << lines[0];
    EXPECT_TRUE(lines[1].starts_with("0,1e+06,")) << lines[1];
    ASSERT_GT(r.peakKiB, 0);
    EXPECT_LT(r.peakKiB, kPeakBoundKiB);
}

TEST(CliSweepStream, TenMillionCasesOnTwoAxesStartWithoutHoldingTheirValues) {
    const auto r = firstRow({"sweep", "--preset", "A3", "--t-end", "0.5", "-q", "-j", "2",
                             "--param", "k6=1e6:2e6:3162", "--param", "k_bs=1e4:2e4:3162:log"});
    const auto lines = splitLines(r.text);
    ASSERT_GE(lines.size(), 2u) << r.text;
    EXPECT_TRUE(lines[1].starts_with("0,1e+06,10000,")) << lines[1];
    ASSERT_GT(r.peakKiB, 0);
    EXPECT_LT(r.peakKiB, kPeakBoundKiB);
}

// The value columns and the definition's axes of a log and a list axis, as the tables had them
// when every text was made up front (shortest round-trip of a (b/a)^(i/(n-1)), ends exact).
TEST(CliSweepStream, ValueTextsAreTheTablesOwn) {
    TempDir tmp;
    const auto r = runCli({"sweep", "--preset", "A3", "--t-end", "0.5", "-q", "--param",
                           "k_bs=1e3:1e5:7:log", "--param", "k6=3.6e5,1.2e6", "--shard", "1/1"},
                          tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(
        r.out.find("\"axes\":[{\"key\":\"k_bs\",\"values\":[\"1000\",\"2154.4346900318837\","
                   "\"4641.588833612778\",\"10000\",\"21544.346900318833\",\"46415.8883361278\","
                   "\"1e+05\"]},{\"key\":\"k6\",\"values\":[\"360000\",\"1200000\"]}]"),
        std::string::npos)
        << r.out;
    const auto lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), 5u + 14u) << r.out;
    std::string columns;
    for (std::size_t i = 5; i < lines.size(); ++i) {
        const auto cells = splitCsv(lines[i]);
        columns += cells[0] + "," + cells[1] + "," + cells[2] + "\n";
    }
    EXPECT_EQ(columns,
              "0,1000,360000\n1,1000,1200000\n2,2154.4346900318837,360000\n"
              "3,2154.4346900318837,1200000\n4,4641.588833612778,360000\n"
              "5,4641.588833612778,1200000\n6,10000,360000\n7,10000,1200000\n"
              "8,21544.346900318833,360000\n9,21544.346900318833,1200000\n"
              "10,46415.8883361278,360000\n11,46415.8883361278,1200000\n12,1e+05,360000\n"
              "13,1e+05,1200000\n");
}

}  // namespace
}  // namespace heavelab::cli::test
