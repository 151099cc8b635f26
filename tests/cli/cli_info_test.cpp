// `heavelab-cli modes`, `params`, `presets`, `signals` and `faults`.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"
#include "model/physics/params.h"
#include "model/io/scenario.h"
#include "model/physics/signal_table.h"
#include "model/training/faults.h"

namespace heavelab::cli::test {
namespace {

using nlohmann::json;

TEST(CliModes, A1MatchesTheReferenceModes) {
    TempDir tmp;
    const auto r = runCli({"modes", "--preset", "A1", "--json"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = json::parse(r.out);
    const std::vector<double> fSpec{0.601, 1.192, 1.924, 4.319};
    const std::vector<double> zSpec{0.111, 0.042, 0.017, 0.045};
    ASSERT_EQ(j["modes"].size(), fSpec.size()) << r.out;
    ASSERT_EQ(j["dofs"].size(), 4u);
    for (std::size_t i = 0; i < fSpec.size(); ++i) {
        const auto& m = j["modes"][i];
        EXPECT_NEAR(m["freq_hz"].get<double>(), fSpec[i], 0.01 * fSpec[i]) << "mode " << i;
        EXPECT_NEAR(m["damping"].get<double>(), zSpec[i], 0.05 * zSpec[i] + 0.0005);
        ASSERT_EQ(m["shape"].size(), 4u);
        double maxAbs = 0;
        for (const auto& v : m["shape"]) maxAbs = std::max(maxAbs, std::abs(v.get<double>()));
        EXPECT_NEAR(maxAbs, 1.0, 1e-12);
    }
    EXPECT_FALSE(j["sub_on"].get<bool>());
    EXPECT_FALSE(j.contains("omega_bs_rad_s"));
}

TEST(CliModes, SubAddsFifthModeAndOmegaBs) {
    TempDir tmp;
    auto r = runCli({"modes", "--preset", "I1", "--json"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = json::parse(r.out);
    ASSERT_EQ(j["modes"].size(), 5u);
    EXPECT_NEAR(j["modes"][4]["freq_hz"].get<double>(), 8.753, 0.01 * 8.753);
    // eq. (10): sqrt((k_bs + k6)/m_bs) with I1's k6 = 3.6e6, k_bs = 3e4, m_bs = 1200
    EXPECT_NEAR(j["omega_bs_rad_s"].get<double>(), std::sqrt((3e4 + 3.6e6) / 1200.0), 1e-9);

    r = runCli({"modes", "--preset", "I1"}, tmp);  // text table
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("f_n [Hz]"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("omega_bs"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("8.75"), std::string::npos) << r.out;
}

TEST(CliModes, SetOverridesApply) {
    TempDir tmp;
    // active_on=0 turns A1 into P0, so the P0 modes of the reference table appear
    const auto r = runCli({"modes", "--preset", "A1", "--set", "active_on=false", "--json"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = json::parse(r.out);
    EXPECT_NEAR(j["modes"][0]["freq_hz"].get<double>(), 0.337, 0.01 * 0.337);
}

TEST(CliParams, ListsEveryKeyInEveryFormat) {
    TempDir tmp;
    auto r = runCli({"params", "--json"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = json::parse(r.out);
    const auto table = paramTable();
    ASSERT_EQ(j.size(), table.size());
    for (std::size_t i = 0; i < table.size(); ++i) {
        EXPECT_EQ(j[i]["key"], std::string(table[i].key));
        EXPECT_EQ(j[i]["unit"], std::string(table[i].unit));
        if (table[i].derivable) {
            EXPECT_TRUE(j[i]["default"].is_null());
        }
    }
    EXPECT_EQ(j[static_cast<int>(P::k6)]["default"].get<double>(), 1.2e6);
    EXPECT_EQ(j[static_cast<int>(P::heave_type)]["default"], "regular");

    r = runCli({"params"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), table.size() + 1);
    for (std::size_t i = 0; i < table.size(); ++i)
        EXPECT_TRUE(lines[i + 1].starts_with(std::string(table[i].key) + " ")) << lines[i + 1];
    EXPECT_NE(r.out.find("derived"), std::string::npos);

    r = runCli({"params", "--markdown"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto md = splitLines(r.out);
    ASSERT_EQ(md.size(), table.size() + 2);
    EXPECT_TRUE(md[0].starts_with("| key | unit | default |"));
    for (std::size_t i = 0; i < table.size(); ++i)
        EXPECT_TRUE(md[i + 2].starts_with("| `" + std::string(table[i].key) + "` |")) << md[i + 2];

    r = runCli({"params", "--markdown", "--json"}, tmp);
    EXPECT_EQ(r.exitCode, 2);
}

TEST(CliPresets, ListsEveryPreset) {
    TempDir tmp;
    auto r = runCli({"presets"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto lines = splitLines(r.out);
    const auto all = presets();
    ASSERT_GE(all.size(), 12u);  // the shipped presets
    ASSERT_EQ(lines.size(), all.size() + 1);
    for (std::size_t i = 0; i < all.size(); ++i)
        EXPECT_TRUE(lines[i + 1].starts_with(all[i].id + " ")) << lines[i + 1];

    r = runCli({"presets", "--json"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = json::parse(r.out);
    ASSERT_EQ(j.size(), all.size());
    for (std::size_t i = 0; i < all.size(); ++i) EXPECT_EQ(j[i]["id"], all[i].id);

    r = runCli({"presets", "--markdown"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto md = splitLines(r.out);
    ASSERT_EQ(md.size(), all.size() + 2);
    EXPECT_EQ(md[0], "| id | title | description |");
    EXPECT_EQ(md[1], "|---|---|---|");
    for (std::size_t i = 0; i < all.size(); ++i)
        EXPECT_EQ(md[i + 2], "| `" + all[i].id + "` | " + all[i].title + " | " + all[i].description + " |");
}

TEST(CliSignals, MarkdownHasOneRowPerSignalWithItsCsvColumn) {
    TempDir tmp;
    const auto r = runCli({"signals", "--markdown"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto md = splitLines(r.out);
    const auto table = signalTable();
    ASSERT_EQ(md.size(), table.size() + 2);
    EXPECT_EQ(md[0], "| key | quantity | unit | CSV column | linear-model output | label |");
    for (std::size_t i = 0; i < table.size(); ++i)
        EXPECT_TRUE(md[i + 2].starts_with("| `" + std::string(table[i].key) + "` |")) << md[i + 2];
    // the CSV's 9th column (t is the 1st) is bit_load in kN, and bit_load is a linear output
    EXPECT_EQ(md[2 + static_cast<std::size_t>(Sig::bit_load)],
              "| `bit_load` | force | `N` | `bit_load [kN]` (9) | yes | bit load F_c |");
    EXPECT_EQ(md[2 + static_cast<std::size_t>(Sig::bit_vel)],
              "| `bit_vel` | velocity | `m/s` |  | no | bit velocity v_b |");
}

TEST(CliFaults, TextAndMarkdownListEveryFault) {
    TempDir tmp;
    auto r = runCli({"faults"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto table = faultTable();
    const auto lines = splitLines(r.out);
    ASSERT_EQ(lines.size(), table.size() + 1);
    for (std::size_t i = 0; i < table.size(); ++i)
        EXPECT_TRUE(lines[i + 1].starts_with(std::string(table[i].key) + " ")) << lines[i + 1];

    r = runCli({"faults", "--markdown"}, tmp);
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto md = splitLines(r.out);
    ASSERT_EQ(md.size(), table.size() + 2);
    EXPECT_EQ(md[2 + static_cast<std::size_t>(FaultId::kSealWear)],
              "| `seal_wear` | seal wear | `F1 <- F1 * size` | factor on F1: default 2, [1, 10] | none | "
              "The compensator seals wear: their Coulomb friction F1 is multiplied by the size. |");
}

}  // namespace
}  // namespace heavelab::cli::test
