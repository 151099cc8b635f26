// Scenario files: presets, round trip, reproducibility, and refusal of bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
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

// The registry is every file of resources/scenarios, once, as its file says, passive baseline
// first; each titled by its id.
TEST(Presets, RegistryHoldsEveryShippedFileOnceWithTitles) {
    std::set<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(HEAVELAB_SCENARIO_DIR))
        if (e.path().extension() == ".json") files.insert(e.path().stem().string());
    const auto all = presets();
    ASSERT_EQ(all.size(), files.size());
    ASSERT_GE(all.size(), 12u);
    EXPECT_EQ(all.front().id, "P0");
    std::set<std::string> ids;
    for (const Scenario& sc : all) {
        ids.insert(sc.id);
        EXPECT_TRUE(files.count(sc.id)) << sc.id;
        EXPECT_EQ(&presetById(sc.id), &sc);
        const Scenario file = loadScenarioFile(std::filesystem::path(HEAVELAB_SCENARIO_DIR) / (sc.id + ".json"));
        EXPECT_EQ(scenarioToJson(file), scenarioToJson(sc)) << sc.id;
        EXPECT_EQ(sc.title.rfind(sc.id + " ", 0), 0u) << sc.title;
        EXPECT_FALSE(sc.description.empty());
        EXPECT_EQ(sc.params[P::t_end], 300);
        EXPECT_EQ(sc.params[P::D_drill], 1500);
        EXPECT_EQ(sc.params[P::W_bit], 60000);
    }
    EXPECT_EQ(ids.size(), all.size());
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

TEST(ScenarioJson, MalformedJsonIsOneLineSayingWhatAndWhereWithoutTheLibraryTag) {
    // columns counted by hand: the 43rd character of line 1 is the '}' after "1e6,"; a token is
    // placed at its last character, the end of the file one past the last
    EXPECT_EQ(errorOf("{\"schema_version\": 1, \"model\": {\"k6\": 1e6,}"),
              "test.json: line 1, column 43: expected a key in double quotes, found '}'");
    // a missing comma between two members: line 3 begins with the second key
    EXPECT_EQ(errorOf("{\"schema_version\": 1,\n  \"t_end\": 10\n  \"id\": \"x\"}"),
              "test.json: line 3, column 6: expected ',' or '}', found a string");
    EXPECT_EQ(errorOf("[1, 2"), "test.json: line 1, column 6: expected ',' or ']', found the end of the file");
    EXPECT_EQ(errorOf(""), "test.json: the file is empty");
    EXPECT_EQ(errorOf(" \n\t\n"), "test.json: the file is empty");
    EXPECT_EQ(errorOf("{\"schema_version\": 1} x"), "test.json: line 1, column 23: text after the end of the JSON value");
    const std::string lit = errorOf("{\"schema_version\": tru}");
    EXPECT_TRUE(lit.starts_with("test.json: line 1, column 23: not a JSON value")) << lit;
    for (const std::string& m : {lit, errorOf("{"), errorOf("{\"a\": 1e999}")}) {
        EXPECT_EQ(m.find("json.exception"), std::string::npos) << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    }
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

TEST(ScenarioJson, EachChoiceKeyListsItsOwnChoices) {
    EXPECT_EQ(errorOf(R"({"schema_version": 1, "model": {"ff_design": 1}})"),
              R"(test.json: "model.ff_design" has type number, expected "single" or "spectrum")");
    EXPECT_EQ(errorOf(R"({"schema_version": 1, "model": {"ff_design": null}})"),
              R"(test.json: "model.ff_design" is null, but it must be "single" or "spectrum")");
    EXPECT_EQ(errorOf(R"({"schema_version": 1, "heave": {"heave_type": true}})"),
              R"(test.json: "heave.heave_type" has type boolean, expected "regular", "jonswap" or "file")");
    EXPECT_EQ(errorOf(R"({"schema_version": 2, "events": [{"t": 1, "set": {"ff_design": 0}}]})"),
              R"(test.json: "events[0].set.ff_design" has type number, expected "single" or "spectrum")");
}
