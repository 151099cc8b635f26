// Scatter diagrams and the operable fraction: the CSV reader (normalisation, Tz columns, one-line
// errors), the Tz -> Tp ratio against the model's own JONSWAP moments, the shipped Northern North
// Sea diagram, the cases of a scatter study, the cell spread and passing seeds, and the operable
// fraction with its bound on a hand-computed 3 x 3 example.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

#include "model/io/scenario.h"
#include "model/physics/heave.h"
#include "model/study/operability.h"
#include "model/study/operable_fraction.h"
#include "model/study/scatter_diagram.h"
#include "tests/model/test_files.h"

namespace heavelab::study {
namespace {

// counts, sum 100; rows Hs 1, 2, 3 m, columns Tp 6, 8, 10 s
const char* kCounts =
    "# a hand-made site\n"
    "Hs\\Tp,6,8,10\n"
    "1,10,20,10\n"
    "2,5,30,5\n"
    "3,0,15,5\n";

std::string errorOf(const std::string& text) {
    return test::refusalOf([&] { parseScatterDiagram(text, "site.csv"); }, "(no error)");
}

TEST(ScatterDiagram, CountsAreNormalisedAndSaySo) {
    const ScatterDiagram d = parseScatterDiagram(kCounts, "site.csv");
    EXPECT_EQ(d.period, ScatterPeriod::kTp);
    EXPECT_EQ(d.hs, (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.periods, (std::vector<double>{6, 8, 10}));
    EXPECT_DOUBLE_EQ(d.total, 100);
    EXPECT_TRUE(d.normalised());
    EXPECT_DOUBLE_EQ(d.probability(0, 1), 0.20);
    EXPECT_DOUBLE_EQ(d.probability(2, 0), 0.0);
    EXPECT_DOUBLE_EQ(d.probability(1, 2), 0.05);
    const ScatterDiagram p = parseScatterDiagram("Hs\\Tz,7\n2,0.25\n3,0.75\n", "p.csv");
    EXPECT_FALSE(p.normalised());
    EXPECT_EQ(p.period, ScatterPeriod::kTz);
}

TEST(ScatterDiagram, BadFilesAreOneLineErrorsNamingTheLine) {
    EXPECT_EQ(errorOf("Tp,6,8\n1,1,1\n"),
              "site.csv: line 1: the first cell is 'Tp', expected 'Hs\\Tp' or 'Hs\\Tz'");
    EXPECT_EQ(errorOf("Hs\\Tp,6,8\n1,1\n"),
              "site.csv: line 2: expected 3 cells (Hs and 2 occurrences), got 2");
    EXPECT_EQ(errorOf("Hs\\Tp,6,8\n1,1,-2\n"),
              "site.csv: line 2: occurrence '-2' (Hs 1 m, Tp 8 s) is not a number >= 0");
    EXPECT_EQ(errorOf("Hs\\Tp,8,6\n1,1,1\n"),
              "site.csv: line 1: Tp bin centres must increase ('6' after 8)");
    EXPECT_EQ(errorOf("Hs\\Tp,6,8\n1,0,0\n"),
              "site.csv: the occurrences sum to 0; at least one cell must be > 0");
    EXPECT_EQ(errorOf("# only a comment\n"), "site.csv: no header row 'Hs\\Tp,...' or 'Hs\\Tz,...'");
    EXPECT_EQ(errorOf("Hs\\Tp,6,8\n1,x,1\n"),
              "site.csv: line 2: occurrence 'x' (Hs 1 m, Tp 6 s) is not a number >= 0");
}

// Tz = 2 pi sqrt(m0 / m2) of the model's spectrum, integrated far beyond its band.
double tzOfModelSpectrum(double tp, double gamma) {
    const double a = 0.01, b = 40;
    const int n = 200000;
    const double dw = (b - a) / n;
    double m0 = 0, m2 = 0;
    for (int i = 0; i < n; ++i) {
        const double w = a + (i + 0.5) * dw;
        const double s = jonswapSpectrum(w, 1.0, tp, gamma);
        m0 += s * dw;
        m2 += s * w * w * dw;
    }
    return 2 * std::numbers::pi * std::sqrt(m0 / m2);
}

TEST(ScatterDiagram, TzIsRunAsThePeakPeriodOfTheSameSpectrum) {
    for (double gamma : {1.0, 3.3, 5.0}) {
        const double tp = tpFromTz(7.0, gamma);
        EXPECT_NEAR(tzOfModelSpectrum(tp, gamma), 7.0, 0.005 * 7.0) << "gamma " << gamma;
    }
}

TEST(ScatterDiagram, ShippedNorthernNorthSeaSumsToOneWithinRounding) {
    const ScatterDiagram d =
        loadScatterDiagram(std::string(HEAVELAB_SCATTER_DIR) + "/northern-north-sea.csv");
    EXPECT_EQ(d.hs.size(), 10u);
    EXPECT_EQ(d.periods.size(), 10u);
    EXPECT_NEAR(d.total, 1.0, 100 * 0.5e-6);  // 100 cells rounded to 6 decimals
    // the mode of the joint model: Hs 1-2 m, Tp 6-8 s
    std::size_t best = 0;
    for (std::size_t k = 0; k < d.occurrence.size(); ++k)
        if (d.occurrence[k] > d.occurrence[best]) best = k;
    EXPECT_EQ(d.hs[best / 10], 1.5);
    EXPECT_EQ(d.periods[best % 10], 7);
}

OperabilityStudy scatterStudy(const ScatterDiagram& d, double minP, long seeds = 1) {
    OperabilityRequest rq;
    rq.scatter = &d;
    rq.minProbability = minP;
    rq.seeds = seeds;
    return makeOperabilityStudy(presetById("J1").params, {}, rq);
}

TEST(ScatterStudy, RunsTheCellsWithProbabilityInCaseOrder) {
    const ScatterDiagram d = parseScatterDiagram(kCounts, "site.csv");
    const OperabilityStudy st = scatterStudy(d, 0.06, 2);
    // p >= 0.06: (1,6) (1,8) (1,10) (2,8) (3,8); p = 0 and p = 0.05 are not run
    ASSERT_EQ(st.caseCount(), 10u);
    const double expect[5][2] = {{1, 6}, {1, 8}, {1, 10}, {2, 8}, {3, 8}};
    for (std::size_t k = 0; k < 10; ++k) {
        const StudyCase c = st.at(k);
        EXPECT_EQ(c.hs, expect[k / 2][0]) << k;
        EXPECT_EQ(c.tp, expect[k / 2][1]) << k;
        EXPECT_EQ(c.seed, st.baseSeed() + k % 2) << k;
    }
    // the scatter is part of the study's identity
    EXPECT_NE(st.id(), scatterStudy(d, 0.0, 2).id());
    EXPECT_NE(st.definitionLine().find("\"run_cells\":[0,1,2,4,7]"), std::string::npos);
}

TEST(ScatterStudy, DurationSetsTheEndOfTheRunAfterTheWindowStart) {
    const ScatterDiagram d = parseScatterDiagram(kCounts, "site.csv");
    OperabilityRequest rq;
    rq.scatter = &d;
    rq.duration = 10800;
    const Params j1 = presetById("J1").params;
    const OperabilityStudy st = makeOperabilityStudy(j1, {}, rq);
    EXPECT_EQ(st.base[P::t_end], j1[P::t_win0] + 10800);
    rq.duration = -1;
    EXPECT_THROW(makeOperabilityStudy(j1, {}, rq), std::invalid_argument);
    rq.duration = 0;
    rq.minProbability = 0.5;  // no cell is that likely
    EXPECT_EQ(test::refusalOf([&] { makeOperabilityStudy(j1, {}, rq); }, "no error"),
              "--min-probability 0.5: no cell of the scatter diagram is left to run");
}

TEST(ScatterStudy, CellSpreadAndPassingSeedsOverTheSeeds) {
    const Criterion c{"bit_pp_kN", true, 10};
    const std::vector<CaseKpi> cases{{1, 6, 4.0}, {1, 6, 12.0}, {1, 6, 7.0}, {2, 6, 3.0}};
    const auto cells = summariseCells(cases, c);
    ASSERT_EQ(cells.size(), 2u);
    EXPECT_EQ(cells[0].passingSeeds, 2u);
    EXPECT_DOUBLE_EQ(*cells[0].spread, 8.0);
    EXPECT_FALSE(cells[0].pass);
    EXPECT_EQ(cells[1].passingSeeds, 1u);
    EXPECT_DOUBLE_EQ(*cells[1].spread, 0.0);
}

CellSummary decided(double hs, double tp, bool pass) {
    CellSummary c;
    c.hs = hs;
    c.tp = tp;
    c.seeds = 1;
    c.passingSeeds = pass ? 1 : 0;
    c.pass = pass;
    return c;
}

// Hand computation over kCounts / 100: pass at Hs 1 (all), Hs 2 at Tp 8 and 10, fail elsewhere.
TEST(OperableFraction, HandComputedThreeByThree) {
    const ScatterDiagram d = parseScatterDiagram(kCounts, "site.csv");
    const OperabilityStudy all = scatterStudy(d, 0.0);
    ASSERT_EQ(all.cellCount(), 8u);  // (3, 6) has p = 0
    std::vector<CellSummary> cells{decided(1, 6, true),  decided(1, 8, true),
                                   decided(1, 10, true), decided(2, 6, false),
                                   decided(2, 8, true),  decided(2, 10, true),
                                   decided(3, 8, false), decided(3, 10, false)};
    const OperableFraction f = operableFraction(all, cells);
    EXPECT_NEAR(f.fraction, (10 + 20 + 10 + 30 + 5) / 100.0, 1e-15);
    EXPECT_TRUE(f.exact());

    // p < 0.06 not run: (2, 6), (2, 10), (3, 10), each 0.05, bound the fraction
    const OperabilityStudy some = scatterStudy(d, 0.06);
    const std::vector<CellSummary> run{cells[0], cells[1], cells[2], cells[4], cells[6]};
    const OperableFraction b = operableFraction(some, run);
    EXPECT_NEAR(b.fraction, 0.70, 1e-15);
    EXPECT_NEAR(b.notRun, 0.15, 1e-15);
    EXPECT_EQ(b.cellsNotRun, 3u);
    EXPECT_NEAR(b.upper(), 0.85, 1e-15);
    EXPECT_FALSE(b.exact());

    // a study stopped early: the cells not finished are undecided, a failing seed decides
    const std::vector<CellSummary> partial{cells[0], cells[6]};
    const OperableFraction u = operableFraction(some, partial);
    EXPECT_NEAR(u.fraction, 0.10, 1e-15);
    EXPECT_NEAR(u.undecided, 0.20 + 0.10 + 0.30, 1e-15);
    EXPECT_NEAR(u.upper(), 0.10 + 0.60 + 0.15, 1e-15);
}

TEST(OperableFraction, OneCellOfProbabilityOneIsThatCellsVerdict) {
    const ScatterDiagram d = parseScatterDiagram("Hs\\Tp,8,10\n1,0,0\n2,1,0\n", "one.csv");
    const OperabilityStudy st = scatterStudy(d, 0.0);
    ASSERT_EQ(st.cellCount(), 1u);
    EXPECT_EQ(operableFraction(st, {decided(2, 8, true)}).fraction, 1.0);
    EXPECT_EQ(operableFraction(st, {decided(2, 8, false)}).fraction, 0.0);
    EXPECT_TRUE(operableFraction(st, {decided(2, 8, false)}).exact());
}

}  // namespace
}  // namespace heavelab::study
