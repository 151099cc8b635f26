// Hostile input, model side: hostile scenario text (deep nesting, duplicate keys, NUL and trailing
// bytes, huge files and keys), message shortening, the atomic output file (regular files,
// symlinks, FIFOs, devices, interruption registry) and metric windows that are empty or too
// long to keep.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "model/analysis/metrics.h"
#include "model/util/output_file.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "model/util/text_limits.h"

using namespace heavelab;
namespace fs = std::filesystem;

namespace {

std::string parseError(const std::string& json) {
    try {
        parseScenario(json, "t.json");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(accepted)";
}

std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

class TmpDir {
  public:
    TmpDir() {
        dir_ = fs::temp_directory_path() /
               ("heavelab_hostile_" + std::to_string(::getpid()) + "_" + std::to_string(n_++));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    ~TmpDir() {
        std::error_code ec;
        fs::remove_all(dir_, ec);
    }
    fs::path operator/(const std::string& name) const { return dir_ / name; }
    // every entry of the directory (temporary files are hidden dot files)
    std::size_t entries() const {
        return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
    }

  private:
    static inline int n_ = 0;
    fs::path dir_;
};

}  // namespace

// ---- nesting depth
TEST(HostileScenario, DeepNestingIsRefusedWithoutRecursion) {
    const std::string deep =
        "{\"schema_version\": " + std::string(70000, '[') + std::string(70000, ']') + "}";
    const std::string e = parseError(deep);
    EXPECT_NE(e.find("nested deeper than 32 levels"), std::string::npos) << e;
    EXPECT_LT(e.size(), 200u);
    // 30 levels are still JSON we read (and refuse for what they are)
    const std::string ok =
        "{\"schema_version\": " + std::string(30, '[') + std::string(30, ']') + "}";
    EXPECT_NE(parseError(ok).find("unsupported schema_version (array)"), std::string::npos)
        << parseError(ok);
}

// ---- duplicate keys
TEST(HostileScenario, DuplicateKeysAreRefusedByName) {
    EXPECT_NE(parseError(R"({"schema_version": 1, "model": {"k6": 1e6}, "model": {"k6": 2e6}})")
                  .find("duplicate key \"model\""),
              std::string::npos);
    EXPECT_NE(parseError(R"({"schema_version": 1, "schema_version": 1})")
                  .find("duplicate key \"schema_version\""),
              std::string::npos);
    EXPECT_NE(parseError(R"({"schema_version": 1, "model": {"k6": 1e6, "k6": 2e6}})")
                  .find("duplicate key \"k6\""),
              std::string::npos);
    // the same key in two different objects is fine
    EXPECT_EQ(parseError(R"({"schema_version": 1, "model": {"k6": 1e6}, "heave": {"Hs": 1.0}})"),
              "(accepted)");
}

// ---- trailing bytes, size cap
TEST(HostileScenario, TextAfterTheJsonValueIsRefused) {
    const std::string base = R"({"schema_version": 1})";
    EXPECT_EQ(parseError(base), "(accepted)");
    EXPECT_NE(parseError(base + " garbage").find("text after the end of the JSON value"), std::string::npos);
    // nlohmann-json stops at a NUL byte; we do not
    EXPECT_NE(parseError(base + std::string(1, '\0') + "garbage").find("NUL byte at offset 21"),
              std::string::npos)
        << parseError(base + std::string(1, '\0') + "garbage");
}

TEST(HostileScenario, UnboundedInputIsCappedWithAClearError) {
    const auto t0 = std::chrono::steady_clock::now();
    try {
        loadScenarioFile("/dev/zero");
        FAIL() << "accepted /dev/zero";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("larger than 4 MiB"), std::string::npos) << e.what();
    }
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(10));
    EXPECT_THROW(loadScenarioFile(""), std::invalid_argument);
    EXPECT_THROW(loadScenarioFile("/"), std::invalid_argument);
}

// ---- long and control-character keys and values in messages
TEST(HostileScenario, HugeKeysAndValuesAreShortenedInMessages) {
    const std::string key(1 << 20, 'k');
    const std::string e1 = parseError("{\"schema_version\": 1, \"" + key + "\": 1}");
    EXPECT_NE(e1.find("unknown top-level key \"kkk"), std::string::npos);
    EXPECT_NE(e1.find("\xE2\x80\xA6\""), std::string::npos) << "cut with an ellipsis";
    EXPECT_LT(e1.size(), 400u);
    const std::string e2 =
        parseError("{\"schema_version\": 1, \"model\": {\"a\\u001b[31m\\nb\": 1}}");
    EXPECT_NE(e2.find("model.a\\x1b[31m\\nb"), std::string::npos) << e2;
    const std::string e3 =
        parseError("{\"schema_version\": 1, \"heave\": {\"heave_type\": \"" + key + "\"}}");
    EXPECT_LT(e3.size(), 400u) << e3.substr(0, 400);
    Params p;
    try {
        p.setFromString("k6", std::string(10 << 20, '9') + "x");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_LT(std::string(e.what()).size(), 300u);
    }
    try {
        presetById(std::string(1 << 20, 'Z'));
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_LT(std::string(e.what()).size(), 300u);
    }
    try {
        presetById("");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_EQ(std::string(e.what()).rfind("empty preset id (available: P0, A1", 0), 0u)
            << e.what();
    }
}

TEST(ShortenForMessage, CutsWithAnEllipsisAndEscapesControlCharacters) {
    EXPECT_EQ(shortenForMessage("k6"), "k6");
    EXPECT_EQ(shortenForMessage("abcdef", 6), "abcdef");
    EXPECT_EQ(shortenForMessage("abcdefg", 6), "abcde\xE2\x80\xA6");
    EXPECT_EQ(shortenForMessage("a\nb\tc\rd\x1b"
                                "e\x7f",
                                100),
              "a\\nb\\tc\\rd\\x1be\\x7f");
    // an escape is never cut in half; it counts as its printed length
    EXPECT_EQ(shortenForMessage("ab\x01xyz", 5), "ab\xE2\x80\xA6");
    // UTF-8 stays whole and counts as one character; invalid bytes are escaped
    EXPECT_EQ(shortenForMessage("\xC3\xA9\xC3\xA9\xC3\xA9", 3), "\xC3\xA9\xC3\xA9\xC3\xA9");
    EXPECT_EQ(shortenForMessage("\xC3\xA9\xC3\xA9\xC3\xA9x", 3), "\xC3\xA9\xC3\xA9\xE2\x80\xA6");
    EXPECT_EQ(shortenForMessage("a\xFF"
                                "b\xC3",
                                100),
              "a\\xffb\\xc3");
    EXPECT_EQ(shortenForMessage("", 5), "");
    EXPECT_EQ(shortenForMessage("abc", 0), "\xE2\x80\xA6");
    // bounded work: 10 MB in well under a second
    const std::string big(10 << 20, '\x01');
    const auto t0 = std::chrono::steady_clock::now();
    const std::string s = shortenForMessage(big);
    EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(100));
    EXPECT_EQ(s.size(), 49u * 4u + 3u);  // 49 escapes of 4 characters + the ellipsis
}

// ---- outputs never destroy what the path names
TEST(OutputFileTest, RegularFileIsReplacedAtomicallyKeepingItsMode) {
    TmpDir d;
    const auto p = d / "out.csv";
    { std::ofstream(p) << "old"; }
    fs::permissions(p, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    {
        OutputFile f(p);
        f.stream() << "new content";
        EXPECT_EQ(slurp(p), "old");  // not yet
        EXPECT_EQ(d.entries(), 2u);  // the target and one hidden temporary
        EXPECT_EQ(liveTempFileCount(), 1);
        f.commit();
    }
    EXPECT_EQ(slurp(p), "new content");
    EXPECT_EQ(d.entries(), 1u);
    EXPECT_EQ(liveTempFileCount(), 0);
    EXPECT_EQ(fs::status(p).permissions() & fs::perms::all,
              fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
    {
        OutputFile f(p);
        f.stream() << "discarded";
    }  // not committed: the target keeps its content, no temporary is left
    EXPECT_EQ(slurp(p), "new content");
    EXPECT_EQ(d.entries(), 1u);
}

TEST(OutputFileTest, SymlinkIsFollowedAndStaysALink) {
    TmpDir d;
    fs::create_directories(d / "sub");
    { std::ofstream(d / "sub" / "real.csv") << "old"; }
    fs::create_symlink("sub/real.csv", d / "link.csv");   // relative link
    fs::create_symlink(d / "link.csv", d / "link2.csv");  // a link to a link
    writeFileAtomically(d / "link2.csv", "data");
    EXPECT_TRUE(fs::is_symlink(d / "link.csv"));
    EXPECT_TRUE(fs::is_symlink(d / "link2.csv"));
    EXPECT_EQ(slurp(d / "sub" / "real.csv"), "data");
    // a dangling link creates its target
    fs::create_symlink("sub/new.csv", d / "dangling.csv");
    writeFileAtomically(d / "dangling.csv", "fresh");
    EXPECT_TRUE(fs::is_symlink(d / "dangling.csv"));
    EXPECT_EQ(slurp(d / "sub" / "new.csv"), "fresh");
    // a loop is an error, not a hang
    fs::create_symlink("loopb", d / "loopa");
    fs::create_symlink("loopa", d / "loopb");
    EXPECT_THROW(OutputFile{d / "loopa"}, OutputError);
}

TEST(OutputFileTest, FifoIsWrittenDirectly) {
    TmpDir d;
    const auto fifo = d / "pipe";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    std::string got;
    std::thread reader([&] { got = slurp(fifo); });
    writeFileAtomically(fifo, "through the pipe");
    reader.join();
    EXPECT_EQ(got, "through the pipe");
    EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(OutputFileTest, DeviceIsWrittenDirectly) {
    writeFileAtomically("/dev/null", "nothing");
    EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(OutputFileTest, DirectoriesAndEmptyNamesAreRefused) {
    TmpDir d;
    EXPECT_THROW(OutputFile{d / ""}, OutputError);
    EXPECT_THROW(OutputFile{fs::temp_directory_path()}, OutputError);
    EXPECT_THROW(OutputFile{d / "missing-dir" / "x.csv"}, OutputError);
    EXPECT_EQ(liveTempFileCount(), 0);
}

TEST(OutputFileTest, InterruptRegistryRemovesLiveTemporaries) {
    TmpDir d;
    OutputFile a(d / "a.csv");
    OutputFile b(d / "b.csv");
    EXPECT_EQ(d.entries(), 2u);
    removeLiveTempFiles();  // what the SIGINT/SIGTERM handler does before _exit
    EXPECT_EQ(d.entries(), 0u);
}

TEST(OutputFileTest, SameFileSeesThroughLinksAndSpellings) {
    TmpDir d;
    { std::ofstream(d / "in.json") << "{}"; }
    fs::create_symlink("in.json", d / "alias.json");
    EXPECT_TRUE(sameFile(d / "in.json", d / "alias.json"));
    EXPECT_TRUE(sameFile(d / "in.json", d / "." / "in.json"));
    EXPECT_TRUE(sameFile(d / "new.csv", d / "x" / ".." / "new.csv"));  // not existing yet
    EXPECT_FALSE(sameFile(d / "in.json", d / "new.csv"));
    EXPECT_TRUE(sameFile("-", "-"));
    EXPECT_FALSE(sameFile("-", d / "in.json"));
}

// ---- metric windows
TEST(MetricsWindowLimits, EmptyWindowGivesNullMetricsAndAWarning) {
    Params p = presetById("A1").params;
    p.set(P::t_end, 0.5);
    p.set(P::dt_out, 0.5);  // the window [0.25, 0.5) holds no sample
    MetricsRecorder rec(p);
    Simulation sim(p);
    sim.advanceTo(0.5, rec);
    EXPECT_TRUE(rec.windowEmpty());
    for (const auto& [name, v] : rec.metrics()) EXPECT_TRUE(std::isnan(v)) << name;
    EXPECT_NE(rec.emptyWindowWarning().find("t_win0 = 100"), std::string::npos)
        << rec.emptyWindowWarning();
}

TEST(MetricsWindowLimits, WindowTooLongToKeepIsRefusedNamingTheKeys) {
    Params p = presetById("A3").params;
    p.set(P::t_end, 1e6);
    p.set(P::dt_out, 1e-4);
    try {
        MetricsRecorder rec(p);
        FAIL() << "accepted a 1e10-sample window";
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        for (const char* k : {"t_win0", "t_end", "dt_out", "9999000000"})
            EXPECT_NE(m.find(k), std::string::npos) << m;
    }
    p.set(P::t_end, 40100.0);
    p.set(P::dt_out, 0.005);
    EXPECT_NO_THROW(MetricsRecorder{p});  // 8e6 samples: the largest window kept
}
