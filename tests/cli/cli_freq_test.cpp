// `heavelab-cli freq`: JSON shape, default grid, phase range, CSV, text, errors; and
// the --f parser directly.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/cli_common.h"
#include "cli/freq_command.h"
#include "cli_test_util.h"
#include "model/analysis/frequency_response.h"
#include "model/analysis/linear_model.h"
#include "model/io/scenario.h"

namespace heavelab::cli::test {
namespace {

using nlohmann::json;

TEST(CliFreq, JsonHasExactlyTheDocumentedShapeOnTheDefaultGrid) {
    TempDir tmp;
    const auto r = runCli({"freq", "--preset", "A3", "--json"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = json::parse(r.out);
    ASSERT_TRUE(j.is_object());
    ASSERT_EQ(j.size(), 3u);
    EXPECT_EQ(j["input"], "heave");
    const auto& f = j["f_Hz"];
    ASSERT_EQ(f.size(), 400u);
    EXPECT_EQ(f.front().get<double>(), 0.02);
    EXPECT_EQ(f.back().get<double>(), 20.0);
    for (std::size_t k = 1; k < f.size(); ++k)
        EXPECT_NEAR(f[k].get<double>() / f[k - 1].get<double>(), std::pow(1000.0, 1.0 / 399),
                    1e-12);
    const auto& outs = j["outputs"];
    for (const char* name : {"bit_load", "rope_load", "stroke"})
        ASSERT_TRUE(outs.contains(name)) << name;
    for (const auto& [name, o] : outs.items()) {
        ASSERT_EQ(o.size(), 2u) << name;
        ASSERT_EQ(o["mag"].size(), 400u) << name;
        ASSERT_EQ(o["phase_deg"].size(), 400u) << name;
        for (std::size_t k = 0; k < 400; ++k) {
            EXPECT_GE(o["mag"][k].get<double>(), 0.0);
            const double ph = o["phase_deg"][k].get<double>();
            EXPECT_GT(ph, -180.0) << name;
            EXPECT_LE(ph, 180.0) << name;
        }
    }
    // the numbers are the model library's, unrounded
    const LinearModel m = buildLinearModel(presetById("A3").params);
    const auto grid = logFrequencyGrid(0.02, 20, 400);
    const FrequencyResponse fr = frequencyResponse(m, "heave", grid);
    for (const auto& o : fr.outputs)
        for (std::size_t k = 0; k < 400; k += 37) {
            EXPECT_EQ(outs[o.output.name]["mag"][k].get<double>(), o.mag[k]);
            EXPECT_EQ(outs[o.output.name]["phase_deg"][k].get<double>(), o.phaseDeg[k]);
        }
    // physical sanity, independent of the code: below the string modes the compensator stays
    // put, so the stroke is minus the heave (|H| ~ 1, phase ~ 180 deg; at 0.02 Hz the 60 s
    // washout is 1.3 % away from a perfect follower)
    EXPECT_NEAR(outs["stroke"]["mag"][0].get<double>(), 1.0, 0.02);
    EXPECT_GT(std::abs(outs["stroke"]["phase_deg"][0].get<double>()), 170.0);
}

TEST(CliFreq, SealForceInputListAndSetOverrides) {
    TempDir tmp;
    auto r = runCli(
        {"freq", "--preset", "I1", "--input", "seal_force", "--f", "0.1, 1.9,4.3", "--json"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    auto j = json::parse(r.out);
    EXPECT_EQ(j["input"], "seal_force");
    ASSERT_EQ(j["f_Hz"], json::parse("[0.1, 1.9, 4.3]"));
    EXPECT_TRUE(j["outputs"].contains("sub_force"));
    // static split of a force on m1 (cf. test_linear_model): rope takes almost all of 1 N at
    // low frequency with the stiff linkage, well below 1 N
    EXPECT_LT(j["outputs"]["rope_load"]["mag"][0].get<double>(), 1.0);

    // --set goes through the validated parameter path: passive has no actuator outputs
    r = runCli({"freq", "--preset", "A3", "--set", "active_on=false", "--f", "0.1", "--json"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    j = json::parse(r.out);
    EXPECT_FALSE(j["outputs"].contains("rod_end"));
    EXPECT_FALSE(j["outputs"].contains("act_force"));
    // a linear grid a:b:n
    r = runCli({"freq", "--preset", "A3", "--f", "1:2:3", "--json"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_EQ(json::parse(r.out)["f_Hz"], json::parse("[1, 1.5, 2]"));
}

TEST(CliFreq, CsvIsWrittenAtomicallyWithUnitsAndTextIsATable) {
    TempDir tmp;
    const auto csv = tmp.path("a3.csv");
    auto r = runCli({"freq", "--preset", "A3", "--f", "0.05:5:11:log", "--csv", csv.string()}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    const auto lines = splitLines(readFile(csv));
    ASSERT_EQ(lines.size(), 12u);
    const auto head = splitCsv(lines[0]);
    EXPECT_EQ(head[0], "f [Hz]");
    EXPECT_EQ(head[1], "bit_load_mag [N/m]");
    EXPECT_EQ(head[2], "bit_load_phase [deg]");
    EXPECT_EQ(head[5], "stroke_mag [m/m]");
    EXPECT_EQ(splitCsv(lines[1])[0], "0.05");
    EXPECT_EQ(splitCsv(lines[11])[0], "5");
    EXPECT_EQ(splitCsv(lines[3]).size(), head.size());
    // nothing but the target in the directory (no temporary left behind)
    std::size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(tmp.dir()))
        files += e.path().extension() == ".csv" ||
                 e.path().filename().string().find("a3") != std::string::npos;
    EXPECT_EQ(files, 1u);

    r = runCli({"freq", "--preset", "A3", "--f", "0.1,1"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("f [Hz]"), std::string::npos);
    EXPECT_NE(r.out.find("|bit_load| [N/m]"), std::string::npos);
    EXPECT_EQ(countNewlines(r.out), 5);  // two title lines, header, two rows
}

struct BadFreq {
    std::vector<std::string> args;
    std::string needle;  // must appear in the one-line message
};

class CliFreqBadInput : public ::testing::TestWithParam<BadFreq> {};

TEST_P(CliFreqBadInput, ExitsTwoWithOneLineNamingTheFieldAndRange) {
    TempDir tmp;
    std::vector<std::string> args{"freq", "--preset", "A3"};
    args.insert(args.end(), GetParam().args.begin(), GetParam().args.end());
    const auto r = runCli(args, tmp);
    EXPECT_EQ(r.exitCode, 2) << r.err;
    EXPECT_EQ(countNewlines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("heavelab-cli: error: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(GetParam().needle), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliFreqBadInput,
    ::testing::Values(
        BadFreq{{"--f", "0:1:3"},
                "--f '0:1:3': frequency 0 Hz is outside the allowed range (0, 1000] Hz"},
        BadFreq{{"--f", "-1"}, "outside the allowed range (0, 1000] Hz"},
        BadFreq{{"--f", "2000"}, "outside the allowed range (0, 1000] Hz"},
        BadFreq{{"--f", "0.1,abc"}, "'abc' is not a number"},
        BadFreq{{"--f", "0.1,,2"}, "empty value"},
        BadFreq{{"--f", "1:2:0:log"}, "n = 0 is outside the allowed range [1, 100000]"},
        BadFreq{{"--f", "1:2:3:cubic"}, "expected a:b:n, a:b:n:log"},
        BadFreq{{"--input", "wind"}, "--input 'wind' is not an input; allowed: heave, seal_force"},
        BadFreq{{"--set", "heave_amp=0"}, "parameter 'heave_amp' = 0 m"},
        BadFreq{{"--set", "k6=-1"}, "parameter 'k6'"},
        BadFreq{{"--json", "--csv", "x.csv"}, "--json excludes --csv"}),
    // each case named by its arguments: "--f 0.1,,2" -> f_0p1__2, "--set k6=-1" -> set_k6_minus1
    [](const ::testing::TestParamInfo<BadFreq>& p) {
        std::string name;
        for (const std::string& arg : p.param.args) {
            if (!name.empty()) name += '_';
            for (std::size_t i = arg.rfind("--", 0) == 0 ? 2 : 0; i < arg.size(); ++i) {
                const char c = arg[i];
                if (std::isalnum(static_cast<unsigned char>(c))) name += c;
                else if (c == '-') name += "minus";
                else if (c == '.') name += 'p';
                else name += '_';
            }
        }
        return name;
    });

TEST(CliFreq, MissingSourceIsAnError) {
    TempDir tmp;
    const auto r = runCli({"freq", "--json"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
}

TEST(ParseFrequencies, ListsAndGrids) {
    EXPECT_EQ(parseFrequencies("0.1,1.9, 4.3"), (std::vector<double>{0.1, 1.9, 4.3}));
    EXPECT_EQ(parseFrequencies("7"), (std::vector<double>{7}));
    const auto g = parseFrequencies("0.02:20:400:log");
    ASSERT_EQ(g.size(), 400u);
    EXPECT_EQ(g.front(), 0.02);
    EXPECT_EQ(g.back(), 20.0);
    EXPECT_EQ(parseFrequencies("1:3:3:lin"), (std::vector<double>{1, 2, 3}));
    EXPECT_THROW(parseFrequencies("1:2"), CliError);
    EXPECT_THROW(parseFrequencies("nan"), CliError);
    EXPECT_THROW(parseFrequencies("1:inf:3"), CliError);
    EXPECT_THROW(parseFrequencies(""), CliError);
}

}  // namespace
}  // namespace heavelab::cli::test
