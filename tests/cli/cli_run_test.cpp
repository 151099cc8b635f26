// `heavelab-cli run`: metrics JSON, CSV trajectory, scenario round trip and input errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "model/io/csv_writer.h"
#include "model/physics/params.h"

namespace heavelab::cli::test {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

std::vector<std::string> keysOf(const ordered_json& j) {
    std::vector<std::string> k;
    for (const auto& [key, value] : j.items()) k.push_back(key);
    return k;
}

TEST(CliRun, A1ShortRunWritesSpecMetricsAndCsv) {
    TempDir tmp;
    const auto csv = tmp.path("a1.csv");
    const auto r = runCli({"run", "--preset", "A1", "--t-end", "20", "--csv", csv.string()}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;

    // metrics on stdout: exactly the 12.3 names in order (A1 has no sub)
    const auto m = ordered_json::parse(r.out);
    EXPECT_EQ(keysOf(m), specMetricNames(false));
    EXPECT_NEAR(m["bit_mean_kN"].get<double>(), 60.0, 0.5);
    EXPECT_EQ(m["off_bottom_frac"].get<double>(), 0.0);
    EXPECT_GT(m["bit_pp_kN"].get<double>(), 0.0);
    EXPECT_GT(m["rope_mean_kN"].get<double>(), 1000.0);  // the string hangs from the rope

    // CSV: header with units, one row per sample t_k = k*dt_out, k = 0..4000
    const auto lines = splitLines(readFile(csv));
    ASSERT_EQ(lines.size(), 1u + 4001u);
    std::string header;
    for (const auto& c : csvColumns()) header += (header.empty() ? "" : ",") + c;
    EXPECT_EQ(lines[0], header);
    EXPECT_NE(lines[0].find("[s]"), std::string::npos);
    EXPECT_NE(lines[0].find("[kN]"), std::string::npos);
    EXPECT_EQ(std::stod(splitCsv(lines[1])[0]), 0.0);
    EXPECT_DOUBLE_EQ(std::stod(splitCsv(lines.back())[0]), 20.0);
    EXPECT_EQ(splitCsv(lines.back()).size(), csvColumns().size());
    // no temporary files left next to the output
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(tmp.dir()),
                            std::filesystem::directory_iterator{}),
              3);  // a1.csv, stdout.txt, stderr.txt
}

TEST(CliRun, MetricsFileAndSubMetrics) {
    TempDir tmp;
    const auto mfile = tmp.path("m.json");
    const auto r = runCli({"run", "--preset", "I1", "--t-end", "4", "--quiet", "--stats",
                           "--metrics", mfile.string()},
                          tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_NE(r.err.find("steps"), std::string::npos) << r.err;  // --stats
    const auto m = ordered_json::parse(readFile(mfile));
    EXPECT_EQ(keysOf(m), specMetricNames(true));
    EXPECT_TRUE(std::isfinite(m["sub_z_mean_m"].get<double>()));
    EXPECT_GT(m["sub_z_pp_mm"].get<double>(), 0.0);  // the sub works under the heave
}

TEST(CliRun, SavedScenarioReproducesTheCsvByteForByte) {
    TempDir tmp;
    const auto saved = tmp.path("saved.json");
    const auto a = tmp.path("a.csv");
    const auto b = tmp.path("b.csv");
    auto r = runCli({"run", "--preset", "A3", "--set", "k6=2e6", "--set", "heave_amp=0.8",
                     "--t-end", "6", "-q", "--csv", a.string(), "--save-scenario",
                     saved.string()},
                    tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const std::string first = r.out;

    // every parameter key is written, with the overrides
    const auto j = json::parse(readFile(saved));
    std::set<std::string> keys;
    std::function<void(const json&)> collect = [&](const json& o) {
        for (const auto& [k, v] : o.items()) {
            keys.insert(k);
            if (v.is_object()) collect(v);
        }
    };
    collect(j);
    for (const auto& s : paramTable()) EXPECT_TRUE(keys.count(std::string(s.key))) << s.key;
    EXPECT_EQ(j["model"]["k6"].get<double>(), 2e6);
    EXPECT_EQ(j["t_end"].get<double>(), 6.0);

    r = runCli({"run", "--scenario", saved.string(), "-q", "--csv", b.string()}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(r.out, first);
    const auto ca = readFile(a);
    EXPECT_EQ(countNewlines(ca), 1 + 1201);
    EXPECT_TRUE(ca == readFile(b)) << "CSV differs after the scenario round trip";
}

TEST(CliRun, SetAcceptsBooleansChoicesAndNullAppliedInOrder) {
    TempDir tmp;
    const auto saved = tmp.path("s.json");
    const auto r = runCli({"run", "--preset", "A1", "--set", "sub_on=true", "--set",
                           "heave_type=jonswap", "--set", "k3=5e6", "--set", "k3=null", "--set",
                           "Hs=2", "--set", "Hs=1.5", "--t-end", "2", "-q", "--save-scenario",
                           saved.string()},
                          tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(keysOf(ordered_json::parse(r.out)), specMetricNames(true));
    const auto j = json::parse(readFile(saved));
    EXPECT_EQ(j["model"]["sub_on"], true);
    EXPECT_EQ(j["heave"]["heave_type"], "jonswap");
    EXPECT_TRUE(j["model"]["k3"].is_null());  // back to derived: the later --set wins
    EXPECT_EQ(j["heave"]["Hs"].get<double>(), 1.5);
    EXPECT_EQ(j["id"], "A1");
    EXPECT_NE(j["description"].get<std::string>().find("--set sub_on=true"), std::string::npos);
}

struct BadInput {
    const char* name;
    std::vector<std::string> args;
    int exitCode;
    std::vector<std::string> mentions;  // substrings the one-line message must contain
};

void PrintTo(const BadInput& c, std::ostream* os) { *os << c.name; }

class CliRunBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliRunBadInput, FailsWithOneLineReason) {
    TempDir tmp;
    writeFile(tmp.path("broken.json"), "{ \"schema_version\": 1, \"model\": { \"k6\": 1e6, }");
    writeFile(tmp.path("unknown_key.json"), R"({"schema_version": 1, "model": {"k7": 1e6}})");
    const auto& c = GetParam();
    std::vector<std::string> args;
    for (const auto& a : c.args)  // @ = the per-test temporary directory
        args.push_back(a.starts_with("@") ? tmp.path(a.substr(1)).string() : a);
    const auto r = runCli(args, tmp);
    EXPECT_EQ(r.exitCode, c.exitCode) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_TRUE(r.err.starts_with("heavelab-cli: error: ")) << r.err;
    EXPECT_EQ(countNewlines(r.err), 1) << r.err;
    for (const auto& s : c.mentions) EXPECT_NE(r.err.find(s), std::string::npos) << r.err;
}

// the allowed range as the parameter table states it, so the test follows the table
std::string rangeOf(const char* key) {
    const auto* s = findParam(key);
    std::string r = "[";
    return r.append(formatValue(s->min)).append(", ").append(formatValue(s->max)).append("]");
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliRunBadInput,
    ::testing::Values(
        BadInput{"OutOfRange", {"run", "--preset", "A1", "--set", "k6=-1"}, 2,
                 {"'k6'", "-1", rangeOf("k6"), "N/m"}},
        BadInput{"UnknownKey", {"run", "--preset", "A1", "--set", "k7=1"}, 2, {"k7"}},
        BadInput{"NoEquals", {"run", "--preset", "A1", "--set", "k6"}, 2, {"key=value", "k6"}},
        BadInput{"NotANumber", {"run", "--preset", "A1", "--set", "k6=abc"}, 2, {"k6", "abc"}},
        BadInput{"BadChoice", {"run", "--preset", "A1", "--set", "heave_type=storm"}, 2,
                 {"heave_type", "storm"}},
        BadInput{"NullForNonDerived", {"run", "--preset", "A1", "--set", "k6=null"}, 2, {"k6"}},
        BadInput{"TEndOutOfRange", {"run", "--preset", "A1", "--t-end", "-5"}, 2, {"t_end"}},
        BadInput{"UnknownPreset", {"run", "--preset", "Z9"}, 2, {"Z9", "A1"}},
        BadInput{"MissingScenarioFile", {"run", "--scenario", "@nope.json"}, 2, {"nope.json"}},
        BadInput{"MalformedScenarioJson", {"run", "--scenario", "@broken.json"}, 2,
                 {"broken.json"}},
        BadInput{"UnknownKeyInScenario", {"run", "--scenario", "@unknown_key.json"}, 2, {"k7"}},
        BadInput{"BhaTooLight", {"run", "--preset", "A1", "--set", "W_bit=800000"}, 2,
                 {"W_bit", "balance"}},
        BadInput{"NoSource", {"run", "--t-end", "5"}, 2, {"--preset"}},
        BadInput{"BothSources", {"run", "--preset", "A1", "--scenario", "@broken.json"}, 2, {}},
        BadInput{"UnwritableCsv", {"run", "--preset", "A1", "--t-end", "0.1", "-q", "--csv",
                                   "@no/such/dir/x.csv"}, 4, {"x.csv"}},
        BadInput{"UnwritableMetrics", {"run", "--preset", "A1", "--metrics", "@no/m.json"}, 4,
                 {"m.json"}},
        BadInput{"UnknownCommand", {"fly"}, 2, {"fly", "run"}}),
    [](const auto& p) { return std::string(p.param.name); });

TEST(CliRun, VersionAndHelp) {
    TempDir tmp;
    auto r = runCli({"--version"}, tmp);
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_NE(r.out.find("heavelab-cli"), std::string::npos) << r.out;
    r = runCli({"run", "--help"}, tmp);
    EXPECT_EQ(r.exitCode, 0);
    for (const char* opt : {"--preset", "--scenario", "--set", "--t-end", "--csv", "--metrics",
                            "--save-scenario", "--quiet"})
        EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(CliRun, TimedEventSwitchesTheActuatorOffAndIsSaved) {
    TempDir tmp;
    const auto in = tmp.path("failure.json");
    writeFile(in, R"({"schema_version": 2, "id": "failure", "model": {"k6": 1.2e6}, "t_end": 20,
        "events": [{"t": 10.0025, "set": {"active_on": false}, "label": "actuator failure"}]})");
    const auto csv = tmp.path("f.csv");
    const auto saved = tmp.path("saved.json");
    const auto r = runCli({"run", "--scenario", in.string(), "--csv", csv.string(), "--save-scenario",
                           saved.string()}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto lines = splitLines(readFile(csv));
    ASSERT_EQ(lines.size(), 1u + 4001u);
    const auto cols = splitCsv(lines[0]);
    const auto col = static_cast<std::size_t>(
        std::find(cols.begin(), cols.end(), "act_force [kN]") - cols.begin());
    ASSERT_LT(col, cols.size());
    double maxBefore = 0;
    for (std::size_t i = 1; i < lines.size(); ++i) {
        const auto f = splitCsv(lines[i]);
        const double t = std::stod(f[0]);
        const double fa = std::stod(f[col]);
        if (t > 10.0025) {
            ASSERT_EQ(fa, 0.0) << lines[i];
        } else {
            maxBefore = std::max(maxBefore, std::abs(fa));
        }
    }
    EXPECT_GT(maxBefore, 1.0);  // kN: the actuator worked before the failure
    const auto j = ordered_json::parse(readFile(saved));
    EXPECT_EQ(j["schema_version"], 2);
    EXPECT_EQ(j["events"][0]["label"], "actuator failure");
    EXPECT_EQ(j["events"][0]["set"]["active_on"], false);
    // the saved file reproduces the run bit for bit
    const auto csv2 = tmp.path("g.csv");
    const auto r2 = runCli({"run", "--scenario", saved.string(), "--csv", csv2.string()}, tmp);
    ASSERT_EQ(r2.exitCode, 0) << r2.err;
    EXPECT_EQ(readFile(csv2), readFile(csv));
    // --t-end shorter than an event: refused with one line
    const auto r3 = runCli({"run", "--scenario", in.string(), "--t-end", "5"}, tmp);
    EXPECT_EQ(r3.exitCode, 2);
    EXPECT_NE(r3.err.find("event 1 (t = 10.0025 s): t is outside the allowed range [0, t_end = 5] s"),
              std::string::npos)
        << r3.err;
    EXPECT_EQ(countNewlines(r3.err), 1) << r3.err;
}

}  // namespace
// Solver failure: 100 000 steps of at most 1 us cannot cover a 1 s output interval, so CVODE
// gives up (CV_TOO_MUCH_WORK) at t = 0.1 s; the CLI exits 3 with one line naming it and the time.
TEST(CliRun, SolverFailureExitsThreeWithWhatAndWhen) {
    TempDir tmp;
    const auto r = runCli({"run", "--preset", "A1", "--t-end", "5", "--set", "max_step=1e-6",
                           "--set", "dt_out=1", "--quiet"},
                          tmp);
    EXPECT_EQ(r.exitCode, 3) << r.err;
    EXPECT_NE(r.err.find("CV_TOO_MUCH_WORK"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("t = 0.1"), std::string::npos) << r.err;
    EXPECT_EQ(countNewlines(r.err), 1) << r.err;
}

}  // namespace heavelab::cli::test
