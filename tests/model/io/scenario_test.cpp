// Scenario files: presets, round trip, reproducibility, and refusal of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "model/io/csv_writer.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {
std::string errorOf(const std::string& json) {
    try {
        parseScenario(json, "test.json");
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "";
}
}  // namespace

TEST(Presets, AllSpecPresetsShipInSpecOrderWithTitles) {
    const std::vector<std::string> ids{"P0", "A1", "A2", "A3", "A4", "A5", "A6", "I1", "I2", "L1", "K0", "J1"};
    const auto all = presets();
    ASSERT_EQ(all.size(), ids.size());
    for (std::size_t i = 0; i < ids.size(); ++i) {
        EXPECT_EQ(all[i].id, ids[i]);
        EXPECT_EQ(all[i].title.rfind(ids[i] + " ", 0), 0u) << all[i].title;
        EXPECT_FALSE(all[i].description.empty());
        EXPECT_EQ(all[i].params[P::t_end], 300);
        EXPECT_EQ(all[i].params[P::D_drill], 1500);
        EXPECT_EQ(all[i].params[P::W_bit], 60000);
    }
}

TEST(Presets, OverridesAreThoseOfThePresetTable) {
    EXPECT_FALSE(presetById("P0").params.flag(P::active_on));
    EXPECT_EQ(presetById("A2").params[P::k6], 3.6e5);
    EXPECT_EQ(presetById("A6").params[P::D_sea], 100);
    EXPECT_TRUE(presetById("I2").params.flag(P::sub_on));
    EXPECT_TRUE(presetById("L1").params.flag(P::linear_seal));
    EXPECT_EQ(presetById("K0").params[P::kh], 1.5e4);
    EXPECT_EQ(presetById("J1").params.heaveType(), HeaveType::kJonswap);
    EXPECT_THROW(presetById("Z9"), std::invalid_argument);
}

TEST(ScenarioJson, RoundTripIsExact) {
    Scenario sc = presetById("I1");
    sc.params.set(P::k6, 1.0 / 3.0 * 1e7);  // not representable in few digits
    sc.params.set(P::k3, 2.2e6);
    const std::string text = scenarioToJson(sc);
    const Scenario back = parseScenario(text);
    EXPECT_EQ(back.params, sc.params);
    EXPECT_EQ(back.id, sc.id);
    EXPECT_EQ(back.title, sc.title);
    EXPECT_EQ(scenarioToJson(back), text);
}

TEST(ScenarioJson, SavedFileReproducesTheRunBitForBit) {
    Scenario sc = presetById("A3");
    sc.params.set(P::t_end, 20);
    const auto path = std::filesystem::temp_directory_path() / "heavelab_test_A3.json";
    saveScenarioFile(sc, path);
    const Scenario loaded = loadScenarioFile(path);
    std::ostringstream a, b;
    CsvSink sa(a), sb(b);
    runToEnd(sc.params, sa);
    runToEnd(loaded.params, sb);
    EXPECT_EQ(a.str(), b.str());
    EXPECT_GT(a.str().size(), 100000u);
    std::filesystem::remove(path);
}

TEST(ScenarioJson, MalformedJsonIsReported) {
    const std::string msg = errorOf("{\"schema_version\": 1, \"model\": {\"k6\": 1e6,}");
    EXPECT_NE(msg.find("test.json"), std::string::npos) << msg;
    EXPECT_NE(msg.find("malformed JSON"), std::string::npos) << msg;
}

TEST(ScenarioJson, MissingOrWrongSchemaVersionIsReported) {
    EXPECT_NE(errorOf("{}").find("schema_version"), std::string::npos);
    EXPECT_NE(errorOf("{\"schema_version\": 7}").find("unsupported schema_version 7"), std::string::npos);
    EXPECT_NE(errorOf("[1, 2]").find("JSON object"), std::string::npos);
}

TEST(ScenarioJson, UnknownKeysAreRefusedByName) {
    EXPECT_NE(errorOf(R"({"schema_version": 1, "model": {"k7": 1}})").find("model.k7"), std::string::npos);
    EXPECT_NE(errorOf(R"({"schema_version": 1, "wave": {}})").find("\"wave\""), std::string::npos);
    EXPECT_NE(errorOf(R"({"schema_version": 1, "model": {"heave_T": 8}})").find("section \"heave\""),
              std::string::npos);
}

TEST(ScenarioJson, OutOfRangeAndWrongTypesNameKeyValueAndRange) {
    const std::string range = errorOf(R"({"schema_version": 1, "model": {"D_sea": 5000}})");
    EXPECT_NE(range.find("model.D_sea"), std::string::npos) << range;
    EXPECT_NE(range.find("5000"), std::string::npos) << range;
    EXPECT_NE(range.find("[50, 3000]"), std::string::npos) << range;
    const std::string type = errorOf(R"({"schema_version": 1, "model": {"k6": "hard"}})");
    EXPECT_NE(type.find("model.k6"), std::string::npos) << type;
    EXPECT_NE(type.find("string"), std::string::npos) << type;
    EXPECT_NE(errorOf(R"({"schema_version": 1, "model": {"D_sea": null}})").find("null"), std::string::npos);
    EXPECT_NE(errorOf(R"({"schema_version": 1, "heave": {"heave_type": "storm"}})").find("heave.heave_type"),
              std::string::npos);
    EXPECT_NE(errorOf(R"({"schema_version": 1, "model": {"sub_on": 2}})").find("sub_on"), std::string::npos);
    EXPECT_NE(errorOf(R"({"schema_version": 1, "t_end": -1})").find("t_end"), std::string::npos);
    EXPECT_NE(errorOf(R"({"schema_version": 1, "model": {"k6": 1e999}})").find("1e999"), std::string::npos);
}

TEST(ScenarioJson, ImpossibleBalancingIsRefusedWhenTheRunStarts) {
    const Scenario sc = parseScenario(R"({"schema_version": 1, "model": {"W_bit": 700000}})");
    EXPECT_THROW({ Simulation sim(sc.params); }, BalanceError);
}

TEST(ScenarioJson, MissingFileIsReportedWithItsPath) {
    try {
        loadScenarioFile("/nonexistent/dir/x.json");
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("/nonexistent/dir/x.json"), std::string::npos);
    }
}
