// heavelab-cli against hostile and careless input, second part: outputs that would replace an
// input, a scenario saved before it is refused, write errors that say why, shard headers that
// lie, scoring sections that cannot score, events cut off by --t-end, parse errors in a user's
// words, and the hang-up and broken-pipe signals.
#include <gtest/gtest.h>

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cli_test_util.h"

extern char** environ;

namespace heavelab::cli::test {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

const std::string kEx1 = std::string(HEAVELAB_EXERCISE_DIR) + "/EX1.json";

void expectOneLine(const CliResult& r, int code, const std::string& what) {
    EXPECT_EQ(r.exitCode, code) << r.err;
    EXPECT_EQ(countNewlines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
}

// A small exercise-like scenario with one labelled event and the given scoring section.
std::string scoredScenario(const std::string& scoring) {
    return R"({"schema_version": 2, "t_end": 20, "metrics": {"t_win0": 5},
               "events": [{"t": 10, "set": {"active_on": false}, "label": "actuator failure"}],
               "scoring": )" +
           scoring + "}";
}

}  // namespace

// ---- an output naming an input
TEST(CliHostileInput, OutputNamingTheScenarioOrAShardIsRefusedByEveryCommand) {
    TempDir tmp;
    const std::string in = tmp.path("in.json").string();
    ASSERT_EQ(runCli({"run", "--preset", "J1", "--t-end", "2", "-q", "--save-scenario", in}, tmp).exitCode, 0);
    const std::string scenario = readFile(in);
    fs::create_symlink("in.json", tmp.path("alias.json"));
    const std::string alias = tmp.path("alias.json").string();

    expectOneLine(runCli({"operability", "--scenario", in, "--hs", "1", "--tp", "10", "-q", "--out", in}, tmp), 2,
                  "--out '");
    expectOneLine(runCli({"operability", "--scenario", in, "--hs", "1", "--tp", "10", "-q", "--out", alias}, tmp), 2,
                  "names the same file as --scenario (an input)");
    expectOneLine(runCli({"freq", "--scenario", in, "--f", "0.1", "--csv", in}, tmp), 2,
                  "--csv '");
    EXPECT_EQ(readFile(in), scenario) << "the input is untouched";

    const std::string part = tmp.path("part1.csv").string();
    ASSERT_EQ(runCli({"sweep", "--preset", "A3", "--t-end", "0.5", "-q", "--param", "k6=1e6,2e6", "--shard", "1/1",
                      "--out", part},
                     tmp)
                  .exitCode,
              0);
    const std::string shard = readFile(part);
    expectOneLine(runCli({"merge", part, "-o", part}, tmp), 2, "-o '");
    EXPECT_EQ(readFile(part), shard) << "the shard is untouched";
}

// ---- validate first, write last
TEST(CliHostileInput, SaveScenarioIsNotReplacedWhenTheScenarioIsRefused) {
    TempDir tmp;
    const auto keep = tmp.path("keep.json");
    writeFile(keep, "precious\n");
    const auto r = runCli({"run", "--scenario", kEx1, "--t-end", "50", "--save-scenario", keep.string(), "-q"}, tmp);
    expectOneLine(r, 2, "event 1 (t = 120 s): t is outside the allowed range [0, t_end = 50] s (--t-end 50)");
    EXPECT_EQ(readFile(keep), "precious\n");
}

// ---- events past a shortened --t-end: refused at once, by every command that runs them
TEST(CliHostileInput, EventsPastAShortenedTEndAreRefusedBeforeAnyRun) {
    TempDir tmp;
    const auto t0 = Clock::now();
    auto r = runCli({"sweep", "--scenario", kEx1, "--t-end", "50", "-q", "--param", "k6=1e6,2e6,3e6"}, tmp);
    expectOneLine(r, 2, "EX1.json: event 1 (t = 120 s): t is outside the allowed range [0, t_end = 50] s");
    EXPECT_LT(Clock::now() - t0, std::chrono::seconds(3)) << "refused before running the cases";
    r = runCli({"compare", "--scenario", kEx1, "--t-end", "50", "--with", "A1"}, tmp);
    expectOneLine(r, 2, "event 1 (t = 120 s)");
    // within t_end, compare runs lane A's events on every lane: lane A's metrics are run's
    const auto c = runCli({"compare", "--scenario", kEx1, "--t-end", "130", "--set", "t_win0=110", "--with", "A3", "--json"}, tmp);
    ASSERT_EQ(c.exitCode, 0) << c.err;
    const auto one = runCli({"run", "--scenario", kEx1, "--t-end", "130", "--set", "t_win0=110", "-q"}, tmp);
    ASSERT_EQ(one.exitCode, 0) << one.err;
    const std::string liftoffs = "\"bit_pp_kN\": ";
    const auto at = one.out.find(liftoffs);
    ASSERT_NE(at, std::string::npos) << one.out;
    const std::string value = one.out.substr(at, one.out.find_first_of(",\n", at) - at);
    EXPECT_NE(c.out.find(value), std::string::npos) << value << "\n" << c.out.substr(0, 2000);
}

TEST(CliHostileInput, EmptyFrequencyListIsRefused) {
    TempDir tmp;
    expectOneLine(runCli({"freq", "--preset", "I1", "--f", ""}, tmp), 2, "--f '': no frequency given");
    expectOneLine(runCli({"freq", "--preset", "I1", "--f", "  "}, tmp), 2, "no frequency given");
}

// ---- write errors say why
TEST(CliHostileInput, WriteErrorsNameThePathAndTheReason) {
    TempDir tmp;
    expectOneLine(runCli({"run", "--preset", "A3", "--t-end", "1", "-q", "--save-scenario", "/dev/full"}, tmp), 4,
                  "cannot write '/dev/full': No space left on device");
    expectOneLine(runCli({"run", "--preset", "A3", "--t-end", "1", "-q", "--csv", "/dev/full"}, tmp), 4,
                  "No space left on device");
    expectOneLine(runCli({"operability", "--preset", "J1", "--t-end", "2", "--hs", "1", "--tp", "10", "-q", "--out",
                          "/dev/full"},
                         tmp),
                  4, "cannot write '/dev/full': No space left on device");
    expectOneLine(runCli({"run", "--preset", "A3", "--t-end", "1", "-q", "--csv", "/proc/heavelab/x.csv"}, tmp), 4,
                  "cannot write '/proc/heavelab/x.csv': No such file or directory");
}

// ---- shard headers that lie: refused in milliseconds, before a byte is written
TEST(CliHostileInput, MergeRefusesHostileShardHeadersAndCellsWithoutWriting) {
    TempDir tmp;
    const std::string part = tmp.path("part.csv").string();
    ASSERT_EQ(runCli({"operability", "--preset", "J1", "--t-end", "2", "--hs", "1,2", "--tp", "10", "-q", "--out", part},
                     tmp)
                  .exitCode,
              0);
    const std::string good = readFile(part);
    const auto lines = splitLines(good);
    ASSERT_EQ(lines.size(), 8u);  // 5 identity lines, the columns, 2 cases
    ASSERT_EQ(lines[4], "# shard: 1/1, cases [0, 2) of 2");
    const std::string out = tmp.path("all.csv").string();
    int files = 0;
    auto withLine = [&](std::size_t i, const std::string& text) {
        std::string s;
        for (std::size_t k = 0; k < lines.size(); ++k) s.append(k == i ? text : lines[k]).append("\n");
        const auto f = tmp.path(std::string("bad").append(std::to_string(++files)).append(".csv"));
        writeFile(f, s);
        return f.string();
    };
    auto withCell = [](const std::string& row, std::size_t i, const std::string& cell) {
        auto f = splitCsv(row);
        f[i] = cell;
        std::string s;
        for (std::size_t k = 0; k < f.size(); ++k) s.append(k == 0 ? "" : ",").append(f[k]);
        return s;
    };
    struct Bad {
        std::string file, what;
    };
    const std::vector<Bad> cases{
        {withLine(4, "# shard: 1/1, cases [0, 2) of 1000000000000"), "T = 1000000000000 is outside the allowed range [1, 100000000]"},
        {withLine(4, "# shard: 1/1, cases [0, 2) of 18446744073709551615"), "is outside the allowed range"},
        {withLine(4, "# shard: 1/1, cases [0, 2) of 100000000"), "shard 1/1 of 100000000 cases holds [0, 100000000)"},
        {withLine(4, "# shard: 1/1, cases [0, 2) of 0"), "T = 0 is outside the allowed range"},
        {withLine(7, lines[7].substr(0, lines[7].rfind(',')) + ",\"=HYPERLINK(\"\"http://x\"\")\""),
         "starts like a spreadsheet formula"},
        {withLine(6, withCell(lines[6], 4, "=1+1")), "'=1+1' is not a number"},
        {withLine(6, withCell(lines[6], 1, "x")), "'x' is not a number"},
        {"/dev/zero", "line 1 is longer than 1 MiB"},
    };
    for (const auto& c : cases) {
        const auto t0 = Clock::now();
        const auto r = runCli({"merge", c.file, "-o", out}, tmp);
        expectOneLine(r, 2, c.what);
        EXPECT_LT(Clock::now() - t0, std::chrono::seconds(3)) << c.file;
        EXPECT_EQ(r.err.find("bad_alloc"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(out)) << c.what;
    }
    // the good shard still merges
    const auto r = runCli({"merge", part, "-o", out}, tmp);
    EXPECT_EQ(r.exitCode, 0) << r.err;
}

// ---- scoring sections that cannot score: refused with the file and the key
TEST(CliHostileInput, ScoringThatCannotScoreIsRefusedNamingTheFileAndTheKey) {
    TempDir tmp;
    struct Bad {
        std::string scoring, what;
    };
    const std::vector<Bad> cases{
        {R"({"rules": {}})", "\"scoring\" weighs nothing"},
        {R"({"rules": {"wob_band": {"weight": 0}}, "reactions": [{"fault": "actuator failure",
             "action": {"key": "active_on", "equals": true}, "weight": 0}]})",
         "\"scoring\" weighs nothing"},
        {R"({"reactions": [{"fault": "actuator failur", "action": {"key": "active_on", "equals": true}}]})",
         "\"scoring.reactions[0].fault\" = \"actuator failur\" is the label of no event (labels: \"actuator failure\")"},
        {R"({"reactions": [{"fault": 3, "action": {"key": "active_on", "equals": true}}]})",
         "\"scoring.reactions[0].fault\" = 3 is outside the event indices [0, 0]"},
        {R"({"from_s": 25})", "\"scoring.from_s\" = 25 is outside the allowed range [0, t_end = 20) s"},
    };
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const auto f = tmp.path(std::string("s").append(std::to_string(i)).append(".json"));
        writeFile(f, scoredScenario(cases[i].scoring));
        // refused by run with and without --score: the file is wrong either way
        expectOneLine(runCli({"run", "--scenario", f.string(), "-q"}, tmp), 2, f.string() + ": " + cases[i].what);
        expectOneLine(runCli({"run", "--scenario", f.string(), "-q", "--score"}, tmp), 2, cases[i].what);
    }
    // a shortened --t-end that puts from_s past the end
    const auto ok = tmp.path("ok.json");
    writeFile(ok, scoredScenario(R"({"from_s": 12})"));
    ASSERT_EQ(runCli({"run", "--scenario", ok.string(), "-q", "--score"}, tmp).exitCode, 0);
    expectOneLine(runCli({"run", "--scenario", ok.string(), "-q", "--score", "--t-end", "11"}, tmp), 2,
                  "\"scoring.from_s\" = 12 is outside the allowed range [0, t_end = 11) s");
}

// ---- parse errors in a user's words, the path once
TEST(CliHostileInput, MalformedScenarioSaysWhatAndWhereOnce) {
    TempDir tmp;
    const auto comma = tmp.path("comma.json");
    writeFile(comma, "{\"schema_version\": 1,\n  \"t_end\": 10\n  \"id\": \"x\"}\n");
    auto r = runCli({"run", "--scenario", comma.string(), "-q"}, tmp);
    expectOneLine(r, 2, comma.string() + ": line 3, column 6: expected ',' or '}', found a string");
    EXPECT_EQ(r.err.find("json.exception"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find(comma.string()), r.err.rfind(comma.string())) << "the path once: " << r.err;
    const auto empty = tmp.path("empty.json");
    writeFile(empty, "");
    expectOneLine(runCli({"run", "--scenario", empty.string(), "-q"}, tmp), 2, empty.string() + ": the file is empty");
}

// ---- hang-up and broken pipe clean up as an interrupt does
TEST(CliHostileInput, SighupAndSigpipeRemoveTheTemporaryOutputs) {
    for (int sig : {SIGHUP, SIGPIPE}) {
        TempDir tmp;
        const auto dir = tmp.path("sweep");
        fs::create_directories(dir);
        std::vector<std::string> all{cliPath(), "sweep", "--preset", "A1", "--t-end", "100000", "--set",
                                     "t_win0=99000", "-q", "--param", "k6=1e6,2e6", "-j", "2", "--out",
                                     (dir / "grid.csv").string()};
        std::vector<char*> argv;
        for (auto& a : all) argv.push_back(a.data());
        argv.push_back(nullptr);
        pid_t pid = -1;
        ASSERT_EQ(posix_spawn(&pid, all[0].c_str(), nullptr, nullptr, argv.data(), environ), 0);
        const auto t0 = Clock::now();
        auto anyTemp = [&] {
            for (const auto& e : fs::directory_iterator(dir))
                if (e.path().filename().string().find(".tmp") != std::string::npos) return true;
            return false;
        };
        while (!anyTemp() && Clock::now() - t0 < std::chrono::seconds(30))
            std::this_thread::sleep_for(std::chrono::milliseconds(10));
        ASSERT_TRUE(anyTemp());
        kill(pid, sig);
        int status = 0;
        waitpid(pid, &status, 0);
        ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
        EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
        EXPECT_TRUE(fs::is_empty(dir)) << "a temporary file was left";
    }
}

}  // namespace heavelab::cli::test
