// `heavelab-cli operability --scatter`: a cell of probability 1 gives its verdict as the operable
// fraction, identical lanes give identical fractions, the fraction of a 3 x 3 diagram is
// sum p x pass over its cells with the cells below --min-probability as a stated bound, the
// spread over the seeds is that of the per-case rows, and bad combinations are one-line errors.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_test_util.h"

namespace heavelab::cli::test {
namespace {

using Json = nlohmann::json;

// short sea states: 30 s judged after 30 s
std::vector<std::string> scatterRun(const std::string& file, std::vector<std::string> more) {
    std::vector<std::string> a{"operability", "--preset", "J1",   "--scatter", file,
                               "--t-end",     "60",       "--set", "t_win0=30", "--quiet"};
    a.insert(a.end(), more.begin(), more.end());
    return a;
}

Json runJson(const std::vector<std::string>& args, const TempDir& tmp) {
    const auto r = runCli(args, tmp);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return Json::parse(r.out);
}

TEST(CliScatter, OneCellOfProbabilityOneGivesThatCellsVerdictAsTheFraction) {
    TempDir tmp;
    const auto file = tmp.path("one.csv");
    writeFile(file, "# one sea state all year\nHs\\Tp,8,10\n0.6,0,0\n1.2,0,1\n");
    const auto run = runCli({"run", "--preset", "J1", "--t-end", "60", "--set", "t_win0=30",
                             "--quiet"},
                            tmp);
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const double pp = Json::parse(run.out)["bit_pp_kN"].get<double>();
    for (const double limit : {pp * 1.01, pp * 0.99}) {
        const Json j = runJson(scatterRun(file.string(), {"--json", "--criterion",
                                                          "bit_pp_kN<=" + std::to_string(limit)}),
                               tmp);
        const Json& lane = j["lanes"][0];
        ASSERT_EQ(lane["cells"].size(), 1u);  // the cells of p = 0 are not run
        const Json& cell = lane["cells"][0];
        EXPECT_EQ(cell["hs"].get<double>(), 1.2);
        EXPECT_EQ(cell["tp"].get<double>(), 10);
        EXPECT_EQ(cell["probability"].get<double>(), 1.0);
        EXPECT_EQ(cell["worst"].get<double>(), pp);  // seed 1 is J1's own sea
        EXPECT_EQ(cell["pass"].get<bool>(), limit > pp);
        EXPECT_EQ(lane["operable_fraction"].get<double>(), limit > pp ? 1.0 : 0.0);
        EXPECT_EQ(lane["operable_fraction_upper"], lane["operable_fraction"]);
    }
}

const char* kCounts = "Hs\\Tp,6,8,10\n0.5,10,20,10\n1.5,5,30,5\n2.5,0,15,5\n";

TEST(CliScatter, TwoIdenticalLanesGiveIdenticalFractions) {
    TempDir tmp;
    const auto file = tmp.path("site.csv");
    writeFile(file, kCounts);
    const Json j = runJson(scatterRun(file.string(), {"--json", "--with", "J1"}), tmp);
    ASSERT_EQ(j["lanes"].size(), 2u);
    EXPECT_EQ(j["lanes"][0]["operable_fraction"], j["lanes"][1]["operable_fraction"]);
    EXPECT_EQ(j["lanes"][0]["cells"], j["lanes"][1]["cells"]);
    EXPECT_EQ(j["lanes"][1]["lane"], "B");
    EXPECT_EQ(j["scatter"]["occurrence_sum"].get<double>(), 100);
    EXPECT_TRUE(j["scatter"]["normalised"].get<bool>());
}

TEST(CliScatter, FractionIsSumOfProbabilityTimesPassWithTheCellsNotRunAsABound) {
    TempDir tmp;
    const auto file = tmp.path("site.csv");
    writeFile(file, kCounts);
    const Json all = runJson(scatterRun(file.string(), {"--json", "--criterion", "bit_pp_kN<=12"}), tmp);
    const Json& cells = all["lanes"][0]["cells"];
    ASSERT_EQ(cells.size(), 8u);  // (2.5, 6) has no occurrence
    double sum = 0, passing = 0;
    for (const auto& c : cells) {
        sum += c["probability"].get<double>();
        if (c["pass"].get<bool>()) passing += c["probability"].get<double>();
    }
    EXPECT_NEAR(sum, 1.0, 1e-15);
    EXPECT_EQ(cells[1]["probability"].get<double>(), 0.2);  // 20 / 100
    const double f = all["lanes"][0]["operable_fraction"].get<double>();
    EXPECT_NEAR(f, passing, 1e-15);
    EXPECT_GT(f, 0.0);  // the small seas pass, the large ones do not
    EXPECT_LT(f, 1.0);

    // p < 0.06: three cells of 0.05 are not run and widen the fraction to a bound
    const Json some = runJson(scatterRun(file.string(), {"--json", "--criterion", "bit_pp_kN<=12",
                                                         "--min-probability", "0.06"}),
                              tmp);
    const Json& lane = some["lanes"][0];
    EXPECT_EQ(lane["cells"].size(), 5u);
    EXPECT_NEAR(lane["probability_not_run"].get<double>(), 0.15, 1e-15);
    EXPECT_NEAR(lane["operable_fraction_upper"].get<double>() - lane["operable_fraction"].get<double>(),
                0.15, 1e-15);
    double passRun = 0;
    for (const auto& c : cells)
        if (c["pass"].get<bool>() && c["probability"].get<double>() >= 0.06)
            passRun += c["probability"].get<double>();
    EXPECT_NEAR(lane["operable_fraction"].get<double>(), passRun, 1e-15);

    const auto text = runCli(scatterRun(file.string(), {"--criterion", "bit_pp_kN<=12",
                                                        "--min-probability", "0.06"}),
                             tmp);
    EXPECT_NE(text.out.find("3 cells with p < 0.06 not run (p = 0.1500), counted as neither pass "
                            "nor fail"),
              std::string::npos)
        << text.out;
    EXPECT_NE(text.out.find("Operable fraction of A (J1): between "), std::string::npos);
}

TEST(CliScatter, SpreadOverTheSeedsIsThatOfTheRowsAndLanesWriteOneCsvEach) {
    TempDir tmp;
    const auto file = tmp.path("one.csv");
    writeFile(file, "Hs\\Tp,10\n1.2,1\n");
    const auto out = tmp.path("op.csv");
    const Json j = runJson(scatterRun(file.string(), {"--json", "--seeds", "2", "--with", "I1",
                                                      "--out", out.string()}),
                           tmp);
    const std::string a = readFile(tmp.path("op-A.csv"));
    EXPECT_FALSE(readFile(tmp.path("op-B.csv")).empty());
    std::vector<double> pp;
    std::size_t col = 0;
    for (const auto& line : splitLines(a)) {
        if (line.empty() || line[0] == '#') continue;
        const auto f = splitCsv(line);
        if (f[0] == "case") {
            for (std::size_t i = 0; i < f.size(); ++i)
                if (f[i] == "bit_pp_kN") col = i;
            continue;
        }
        pp.push_back(std::stod(f[col]));
    }
    ASSERT_EQ(pp.size(), 2u);
    const Json& cell = j["lanes"][0]["cells"][0];
    EXPECT_DOUBLE_EQ(cell["spread"].get<double>(), std::abs(pp[0] - pp[1]));
    EXPECT_EQ(cell["seeds"].get<int>(), 2);
}

TEST(CliScatter, BadCombinationsAreOneLineErrors) {
    TempDir tmp;
    const auto file = tmp.path("site.csv");
    writeFile(file, kCounts);
    auto err = [&](const std::vector<std::string>& args) {
        const auto r = runCli(args, tmp);
        EXPECT_EQ(r.exitCode, 2) << r.out;
        EXPECT_EQ(countNewlines(r.err), 1) << r.err;
        return r.err;
    };
    EXPECT_NE(err(scatterRun(file.string(), {"--hs", "1"})).find("give either --scatter or --hs and --tp"),
              std::string::npos);
    EXPECT_NE(err(scatterRun(tmp.path("none.csv").string(), {}))
                  .find("none.csv: cannot open the scatter diagram"),
              std::string::npos);
    EXPECT_NE(err({"operability", "--preset", "J1", "--hs", "1", "--tp", "8",
                   "--min-probability", "0.1"})
                  .find("--min-probability needs --scatter"),
              std::string::npos);
    EXPECT_NE(err({"operability", "--preset", "J1"}).find("--hs and --tp are required"),
              std::string::npos);
    EXPECT_NE(err(scatterRun(file.string(), {"--min-probability", "1"})).find("must be in [0, 1)"),
              std::string::npos);
}

}  // namespace
}  // namespace heavelab::cli::test
