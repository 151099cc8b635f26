// The heave section's files in scenario files: a relative vessel_rao or heave_file is relative
// to the scenario file's folder, the saved file names them and reproduces the run's Params, a bad
// file is refused naming the key and the line, and the vessel stays the lane's on lane A's sea.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "model/io/scenario.h"
#include "model/physics/heave_record.h"
#include "model/physics/vessel_rao.h"
#include "model/run/lanes.h"

using namespace heavelab;
namespace fs = std::filesystem;

namespace {

fs::path freshDir(const std::string& name) {
    const fs::path d = fs::path(::testing::TempDir()) / name;
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

void write(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

const char* kRao = "period_s,amplitude_m_per_m,phase_deg\n6,0.2,-150\n12,0.8,-60\n24,1.0,-5\n";

std::string heaveCsv() {
    std::string s = "t_s,heave_m\n";
    for (int i = 0; i <= 3100; ++i) s += std::to_string(i * 0.1) + "," + std::to_string(0.5 * std::sin(0.6 * i * 0.1)) + "\n";
    return s;
}

}  // namespace

TEST(ScenarioHeaveFiles, RelativePathsAreRelativeToTheScenarioFolderAndSavedBack) {
    const fs::path dir = freshDir("scenario_files");
    fs::create_directories(dir / "data");
    write(dir / "data" / "rao.csv", kRao);
    write(dir / "s.json", R"({"schema_version": 1, "heave": {"vessel": "file",
        "vessel_rao": "data/rao.csv", "heave_type": "jonswap"}})");
    const Scenario sc = loadScenarioFile(dir / "s.json");
    EXPECT_EQ(sc.params.vessel(), Vessel::kFile);
    ASSERT_NE(sc.params.vesselRao(), nullptr);
    EXPECT_EQ(*sc.params.vesselRao(), loadVesselRao(dir / "data" / "rao.csv"));
    EXPECT_EQ(fs::path(sc.params.path("vessel_rao")), fs::absolute(dir / "data" / "rao.csv"));
    // saved elsewhere, the file names the table by its absolute path and reads back equal
    const fs::path other = freshDir("scenario_files_saved");
    saveScenarioFile(sc, other / "copy.json");
    const Scenario back = loadScenarioFile(other / "copy.json");
    EXPECT_EQ(back.params, sc.params);
    EXPECT_NE(scenarioToJson(back).find("\"vessel_rao\": \"" + sc.params.path("vessel_rao")),
              std::string::npos);
}

TEST(ScenarioHeaveFiles, MeasuredHeaveFileIsReadAndChecked) {
    const fs::path dir = freshDir("scenario_mru");
    write(dir / "mru.csv", heaveCsv());
    write(dir / "m.json", R"({"schema_version": 1, "heave": {"heave_type": "file",
        "heave_file": "mru.csv"}, "t_end": 300})");
    const Scenario sc = loadScenarioFile(dir / "m.json");
    ASSERT_TRUE(sc.params.heaveRecord());
    EXPECT_NEAR(sc.params.heaveRecord()->duration(), 310.0, 1e-9);
    write(dir / "long.json", R"({"schema_version": 1, "heave": {"heave_type": "file",
        "heave_file": "mru.csv"}, "t_end": 400})");
    EXPECT_THROW(loadScenarioFile(dir / "long.json"), std::invalid_argument);
}

TEST(ScenarioHeaveFiles, BadFilesAreRefusedNamingTheKeyAndTheLine) {
    const fs::path dir = freshDir("scenario_bad");
    write(dir / "rao.csv", "period_s,amplitude_m_per_m,phase_deg\n6,0.2,0\n12,x,0\n24,1,0\n");
    write(dir / "s.json", R"({"schema_version": 1, "heave": {"vessel": "file", "vessel_rao": "rao.csv"}})");
    try {
        loadScenarioFile(dir / "s.json");
        FAIL();
    } catch (const std::invalid_argument& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("\"heave.vessel_rao\": "), std::string::npos) << m;
        EXPECT_NE(m.find("rao.csv: line 3: amplitude_m_per_m = 'x' is not a finite number"),
                  std::string::npos)
            << m;
    }
    EXPECT_EQ([&] {
        try {
            parseScenario(R"({"schema_version": 1, "heave": {"heave_file": 3}})", "t.json");
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        return std::string();
    }(),
              R"(t.json: "heave.heave_file" has type number, expected a file name)");
    // vessel = file without its table
    EXPECT_THROW(parseScenario(R"({"schema_version": 1, "heave": {"vessel": "file"}})", "t.json"),
                 std::invalid_argument);
}

TEST(ScenarioHeaveFiles, DefaultScenarioNamesNoFilesAndVesselNone) {
    const std::string json = scenarioToJson(presetById("A3"));
    EXPECT_NE(json.find("\"vessel\": \"none\""), std::string::npos);
    EXPECT_EQ(json.find("vessel_rao"), std::string::npos);
    EXPECT_EQ(json.find("heave_file"), std::string::npos);
    EXPECT_EQ(parseScenario(json).params, presetById("A3").params);
}

TEST(ScenarioHeaveFiles, EachLaneKeepsItsVesselOnLaneASeaAndFile) {
    const fs::path dir = freshDir("scenario_lanes");
    write(dir / "mru.csv", heaveCsv());
    Params a = presetById("A3").params;
    a.setFromString("vessel", "semisub");
    Params b = presetById("I1").params;
    b.setFromString("vessel", "drillship");
    b.set(P::heave_amp, 2.0);
    const Params onSea = onTheSeaOf(b, a);
    EXPECT_EQ(onSea.vessel(), Vessel::kDrillship);
    EXPECT_EQ(onSea[P::heave_amp], a[P::heave_amp]);
    Params measured = presetById("A3").params;
    measured.setFromString("heave_type", "file");
    measured.setFromString("heave_file", (dir / "mru.csv").string());
    const Params c = onTheSeaOf(presetById("I1").params, measured);
    EXPECT_EQ(c.heaveType(), HeaveType::kFile);
    EXPECT_EQ(c.heaveRecord(), measured.heaveRecord());
    EXPECT_EQ(c.path("heave_file"), measured.path("heave_file"));
}
