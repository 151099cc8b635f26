// Unit tests of the study engine (model/study): sweep axis SPEC parsing, case order, shards.
#include <algorithm>
#include <gtest/gtest.h>

#include <stdexcept>

#include "model/study/axis.h"
#include "model/study/shard.h"
#include "model/study/sweep.h"
#include "tests/model/test_files.h"

namespace heavelab::study {
namespace {

TEST(SweepGrid, LinearLogAndListSpecs) {
    auto a = parseSweepAxis("k6=1e6:2e6:5");
    EXPECT_EQ(a.spec->key, "k6");
    // shortest round-trip text (std::to_chars)
    EXPECT_EQ(a.texts(), (std::vector<std::string>{"1e+06", "1250000", "1500000", "1750000",
                                                  "2e+06"}));
    a = parseSweepAxis("k_bs=1e3:1e5:3:log");
    ASSERT_EQ(a.size(), 3u);
    EXPECT_EQ(a.text(0), "1000");
    EXPECT_EQ(a.text(1), "10000");  // a decade sweep hits the decades exactly
    EXPECT_EQ(a.text(2), "1e+05");
    a = parseSweepAxis("heave_type=regular, jonswap");
    EXPECT_EQ(a.texts(), (std::vector<std::string>{"regular", "jonswap"}));
    a = parseSweepAxis("k6=7e5:9e5:1");
    EXPECT_EQ(a.texts(), (std::vector<std::string>{"7e+05"}));
}

TEST(SweepGrid, RejectsMalformedSpecs) {
    for (const char* bad : {"k6", "=1,2", "k6=", "k6=1,,2", "k6=1:2", "k6=1:2:x", "k6=1:2:3:sqrt",
                            "k6=a:2:3", "k6=1:2:0", "k6=-1:2:3:log", "nosuch=1"})
        EXPECT_THROW(parseSweepAxis(bad), std::invalid_argument) << bad;
}

TEST(SweepGrid, CasesAreRowMajorFirstAxisOuter) {
    std::vector<SweepAxis> axes{parseSweepAxis("k6=1,2"), parseSweepAxis("k_bs=10,20,30")};
    ASSERT_EQ(caseCount(axes), 6u);
    EXPECT_EQ(caseCoordinates(axes, 0), (std::vector<std::size_t>{0, 0}));
    EXPECT_EQ(caseCoordinates(axes, 2), (std::vector<std::size_t>{0, 2}));
    EXPECT_EQ(caseCoordinates(axes, 3), (std::vector<std::size_t>{1, 0}));
    EXPECT_EQ(caseCoordinates(axes, 5), (std::vector<std::size_t>{1, 2}));
}

TEST(SweepGrid, ShardsCoverTheCasesOnceInOrder) {
    for (std::size_t total : {0u, 1u, 7u, 40u, 101u})
        for (long n : {1L, 2L, 3L, 8L, 50L}) {
            std::size_t expectBegin = 0;
            for (long i = 1; i <= n; ++i) {
                const auto r = shardRange(total, {i, n});
                EXPECT_EQ(r.begin, expectBegin);
                EXPECT_LE(r.end - r.begin, total / static_cast<std::size_t>(n) + 1);
                expectBegin = r.end;
            }
            EXPECT_EQ(expectBegin, total);
        }
    EXPECT_EQ(parseShard("2/5").index, 2);
    EXPECT_EQ(parseShard("2/5").count, 5);
    for (const char* bad : {"0/3", "4/3", "1/0", "-1/3", "1", "a/b", "1/2/3", "/2", "1/"})
        EXPECT_THROW(parseShard(bad), std::invalid_argument) << bad;
}

// The shard count for a cap of K cases per shard is the fewest shards whose blocks all hold at
// most K cases: N = ceil(T / K), and N - 1 shards would leave a block over K.
TEST(SweepGrid, ShardCountForACapIsTheFewestShardsWithinIt) {
    for (std::size_t total : {0u, 1u, 7u, 8u, 400u, 1210u})
        for (std::size_t cap : {1u, 2u, 3u, 7u, 100u, 5000u}) {
            const long n = shardCountFor(total, cap);
            EXPECT_EQ(n, std::max<long>(1, static_cast<long>((total + cap - 1) / cap)));
            for (long i = 1; i <= n; ++i) EXPECT_LE(shardRange(total, {i, n}).size(), cap);
            if (n > 1) {
                std::size_t largest = 0;
                for (long i = 1; i < n; ++i)
                    largest = std::max(largest, shardRange(total, {i, n - 1}).size());
                EXPECT_GT(largest, cap) << total << " cases, cap " << cap;
            }
        }
    EXPECT_EQ(shardCountFor(400, 7), 58);
    EXPECT_THROW(shardCountFor(10, 0), std::invalid_argument);
}

// total * i can overflow 64 bits; the slices must stay exact for any i/N.
TEST(SweepGrid, ShardRangeIsExactForHugeIndices) {
    const long big = 9223372036854775807L;
    EXPECT_EQ(shardRange(2, {big, big}).begin, 1u);
    EXPECT_EQ(shardRange(2, {big, big}).end, 2u);
    EXPECT_EQ(shardRange(10, {1, big}).end, 0u);
    // floor(10^7 * (2^62) / (2^63 - 1)) = 5 000 000 (just above one half)
    EXPECT_EQ(shardRange(10'000'000, {4611686018427387904L, big}).end, 5'000'000u);
    std::size_t covered = 0;
    for (long i : {big - 2, big - 1, big}) {
        const auto r = shardRange(3, {i, big});
        EXPECT_LE(r.begin, r.end);
        covered += r.end - r.begin;
    }
    // floor(3 (N-3) / N) = 2: only case 2 is in the last three slices (in the very last one)
    EXPECT_EQ(covered, 1u);
    EXPECT_EQ(shardRange(3, {big, big}).begin, 2u);
}

}  // namespace
}  // namespace heavelab::study

// ---- runner (model/study/runner.h)

#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>

#include "model/io/scenario.h"
#include "model/study/operability.h"
#include "model/study/runner.h"
#include "model/study/study_file.h"

namespace heavelab::study {
namespace {

TEST(StudyRunner, DeliversEveryCaseOnceInOrderAndProgressCountsUp) {
    for (unsigned jobs : {1u, 2u, 3u, 8u}) {
        const std::size_t n = 41;
        std::vector<std::size_t> value(n, 0);
        std::vector<std::size_t> delivered, progressed;
        std::vector<std::size_t> dones;
        std::mutex m;  // progress is serialised by the runner; the lock makes TSan-free reads
        RunControl c;
        c.jobs = jobs;
        c.progress = [&](const Progress& p) {
            std::lock_guard lock(m);
            EXPECT_EQ(p.total, n);
            dones.push_back(p.done);
            progressed.push_back(p.index);
        };
        const auto s = runCases(
            n, c,
            [&](std::size_t i) {
                // uneven case costs so completion order differs from case order
                std::this_thread::sleep_for(std::chrono::microseconds((i * 7919) % 300));
                value[i] = i * i;
            },
            [&](std::size_t i) {
                EXPECT_EQ(value[i], i * i);  // the case's result is there when delivered
                std::lock_guard lock(m);
                EXPECT_NE(std::find(progressed.begin(), progressed.end(), i), progressed.end())
                    << "progress of case " << i << " comes before its delivery";
                delivered.push_back(i);
            });
        EXPECT_EQ(s.total, n);
        EXPECT_EQ(s.finished, n);
        EXPECT_FALSE(s.cancelled);
        ASSERT_EQ(delivered.size(), n) << jobs;
        for (std::size_t i = 0; i < n; ++i) {
            EXPECT_EQ(delivered[i], i);
            EXPECT_EQ(dones[i], i + 1);  // 1, 2, ..., n
        }
        std::sort(progressed.begin(), progressed.end());
        for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(progressed[i], i);
    }
}

TEST(StudyRunner, JobCountIsBoundedByTheCases) {
    EXPECT_EQ(resolveJobs(4, 2), 2u);
    EXPECT_EQ(resolveJobs(4, 0), 1u);
    EXPECT_EQ(resolveJobs(1, 100), 1u);
    EXPECT_GE(resolveJobs(0, 100), 1u);
    std::size_t calls = 0;
    const auto s = runCases(0, {}, [&](std::size_t) { ++calls; });
    EXPECT_EQ(calls, 0u);
    EXPECT_EQ(s.finished, 0u);
    EXPECT_FALSE(s.cancelled);
}

TEST(StudyRunner, CancelStopsBetweenCasesAndSaysHowManyFinished) {
    // one job: exact, cases 0..3 finish, 4.. never start
    {
        std::atomic<bool> cancel{false};
        RunControl c;
        c.jobs = 1;
        c.cancel = &cancel;
        std::vector<std::size_t> ran, delivered;
        const auto s = runCases(
            100, c,
            [&](std::size_t i) {
                ran.push_back(i);
                if (i == 3) cancel = true;
            },
            [&](std::size_t i) { delivered.push_back(i); });
        EXPECT_TRUE(s.cancelled);
        EXPECT_EQ(s.finished, 4u);
        EXPECT_EQ(ran, (std::vector<std::size_t>{0, 1, 2, 3}));
        EXPECT_EQ(delivered, ran);
    }
    // three jobs: the running cases finish, no new one starts; what finished is delivered once,
    // in increasing order, and counted
    {
        std::atomic<bool> cancel{false};
        RunControl c;
        c.jobs = 3;
        c.cancel = &cancel;
        std::atomic<std::size_t> ran{0};
        std::vector<std::size_t> delivered;
        const auto s = runCases(
            1000, c,
            [&](std::size_t i) {
                ++ran;
                if (i == 5) cancel = true;
                std::this_thread::sleep_for(std::chrono::milliseconds(2));
            },
            [&](std::size_t i) { delivered.push_back(i); });
        EXPECT_TRUE(s.cancelled);
        EXPECT_EQ(s.finished, ran.load());
        EXPECT_EQ(delivered.size(), s.finished);
        EXPECT_TRUE(std::is_sorted(delivered.begin(), delivered.end()));
        EXPECT_GE(s.finished, 6u);
        EXPECT_LE(s.finished, 6u + 3u);  // at most one more case per job after case 5
    }
}

TEST(StudyRunner, AnExceptionFromACaseStopsTheRunAndPropagates) {
    RunControl c;
    // one job: exactly cases 0..7 ran
    c.jobs = 1;
    std::atomic<std::size_t> ran{0};
    auto throwAt7 = [&](std::size_t i) {
        ++ran;
        if (i == 7) throw std::runtime_error("case 7");
    };
    EXPECT_THROW(runCases(10000, c, throwAt7), std::runtime_error);
    EXPECT_EQ(ran.load(), 8u);
    // two jobs: no new case starts once the failure is recorded. The other job may still finish
    // the cases it takes while the throwing one unwinds, so the cases take 1 ms each: running
    // all 2000 would need the throwing job descheduled for about 2 s.
    c.jobs = 2;
    ran = 0;
    EXPECT_THROW(runCases(2000, c,
                          [&](std::size_t i) {
                              throwAt7(i);
                              std::this_thread::sleep_for(std::chrono::milliseconds(1));
                          }),
                 std::runtime_error);
    EXPECT_LT(ran.load(), 2000u);
    // and from deliver (a full disk while writing rows)
    EXPECT_THROW(runCases(
                     1000, c, [](std::size_t) {},
                     [](std::size_t i) {
                         if (i == 3) throw std::runtime_error("disk full");
                     }),
                 std::runtime_error);
}

// The same table for any job count (the rows are text, compared byte for byte).
TEST(StudySweep, TablesAreIdenticalForOneTwoAndThreeJobs) {
    Params base = presetById("A3").params;
    base.set(P::t_end, 12.0);
    base.set(P::t_win0, 4.0);
    const Sweep s = makeSweep(base, {}, {"k6=1e6:4e6:3:log", "heave_amp=0.3,0.6"});
    ASSERT_EQ(s.caseCount(), 6u);
    std::vector<std::string> tables;
    for (unsigned jobs : {1u, 2u, 3u}) {
        RunControl c;
        c.jobs = jobs;
        std::string table = sweepColumnLine(s);
        const auto run = runSweep(s, c, {0, s.caseCount()},
                                  [&](const SweepCaseResult& r) { table += sweepCsvRow(s, r); });
        ASSERT_EQ(run.cases.size(), 6u);
        for (std::size_t i = 0; i < 6; ++i) {
            EXPECT_EQ(run.cases[i].index, i);
            EXPECT_TRUE(run.cases[i].result.ok()) << run.cases[i].result.error;
        }
        tables.push_back(table);
    }
    EXPECT_EQ(tables[0], tables[1]);
    EXPECT_EQ(tables[0], tables[2]);
    // a case of the sweep is the plain run of its parameter set, bit for bit
    const auto one = runCase(s.paramsFor(4));
    EXPECT_EQ(one.metrics, runSweep(s, {}).cases[4].result.metrics);
}

TEST(StudySweep, CaseValuesAndChecks) {
    Params base = presetById("A1").params;
    base.set(P::t_end, 1.0);
    const Sweep s = makeSweep(base, {}, {"k6=1e6,2e6", "heave_type=regular,jonswap"});
    const auto r = runSweepCase(s, 3);  // k6 = 2e6, jonswap
    EXPECT_EQ(r.coordinates, (std::vector<std::size_t>{1, 1}));
    EXPECT_EQ(r.values, (std::vector<double>{2e6, static_cast<double>(HeaveType::kJonswap)}));
    EXPECT_EQ(r.valueTexts, (std::vector<std::string>{"2e+06", "jonswap"}));
    EXPECT_EQ(s.label(3), "k6=2e6 heave_type=jonswap");
    EXPECT_EQ(s.id(), fnv1a64Hex(s.definitionLine()));
    // one-line messages naming the field and the range
    auto message = [&](const std::vector<std::string>& axes) {
        return test::refusalOf([&] { makeSweep(base, {}, axes); }, "no error");
    };
    EXPECT_EQ(message({"k6=1", "k_bs=1", "c6=1"}), "--param: at most two parameters can be swept");
    EXPECT_EQ(message({"k6=1e6", "k6=2e6"}), "--param: 'k6' is swept twice");
    EXPECT_EQ(message({"k6=-1,1e6"}).rfind("--param 'k6=-1,1e6': parameter 'k6' = -1 is outside "
                                           "the allowed range [10000, 1e+09]",
                                           0),
              0u);
    // a GUI's range editor builds the same axis from numbers
    const auto a = rangeAxis(paramSpec(P::k6), 1e6, 1e8, 3, true);
    ASSERT_EQ(a.size(), 3u);
    EXPECT_EQ(a.text(0), "1e+06");  // end points exact
    EXPECT_NEAR(std::stod(a.text(1)), 1e7, 1e7 * 1e-14);  // geometric mean of the ends
    EXPECT_EQ(a.text(2), "1e+08");
    EXPECT_THROW(rangeAxis(paramSpec(P::k6), 0, 1e8, 3, true), std::invalid_argument);
    EXPECT_THROW(rangeAxis(paramSpec(P::k6), 1e6, 1e8, 0, false), std::invalid_argument);
}

// ---- operability (model/study/operability.h)

TEST(StudyOperability, CellSummaryIsMeanWorstPassAndMargin) {
    const Criterion le = parseCriterion("bit_pp_kN<=10", metricNames(false));
    const std::vector<CaseKpi> cases{
        {0.6, 8, 4.0}, {0.6, 8, 9.0}, {0.6, 8, 5.0},     // mean 6, worst 9: PASS, margin 1
        {0.6, 12, 8.0}, {0.6, 12, 12.5}, {0.6, 12, 9.5},  // worst 12.5: FAIL, margin -2.5
        {1.8, 8, 3.0}, {1.8, 8, std::nullopt}, {1.8, 8, 4.0}};  // a failed run fails the cell
    const auto cells = summariseCells(cases, le);
    ASSERT_EQ(cells.size(), 3u);
    EXPECT_EQ(cells[0].hs, 0.6);
    EXPECT_EQ(cells[0].tp, 8);
    EXPECT_EQ(cells[0].seeds, 3u);
    EXPECT_DOUBLE_EQ(*cells[0].mean, 6.0);
    EXPECT_EQ(*cells[0].worst, 9.0);
    EXPECT_TRUE(cells[0].pass);
    EXPECT_DOUBLE_EQ(*cells[0].margin, 1.0);
    EXPECT_DOUBLE_EQ(*cells[1].mean, 10.0);
    EXPECT_EQ(*cells[1].worst, 12.5);
    EXPECT_FALSE(cells[1].pass);
    EXPECT_DOUBLE_EQ(*cells[1].margin, -2.5);
    EXPECT_EQ(cells[2].failedRuns, 1u);
    EXPECT_DOUBLE_EQ(*cells[2].mean, 3.5);
    EXPECT_EQ(*cells[2].worst, 4.0);
    EXPECT_FALSE(cells[2].pass);
    // ">=": the worst is the smallest, the margin worst - value
    const Criterion ge = parseCriterion("bit_pp_kN>=5", metricNames(false));
    const auto g = summariseCells({cases.begin(), cases.begin() + 3}, ge);
    EXPECT_EQ(*g[0].worst, 4.0);
    EXPECT_FALSE(g[0].pass);
    EXPECT_DOUBLE_EQ(*g[0].margin, -1.0);
}

TEST(StudyOperability, CaseOrderSeedsAndChecks) {
    const Scenario j1 = presetById("J1");
    OperabilityRequest rq{"0.6,1.8", "8:12:3", 2, "bit_pp_kN<=10"};
    const auto st = makeOperabilityStudy(j1.params, j1.events, rq);
    EXPECT_EQ(st.caseCount(), 12u);
    EXPECT_EQ(st.tp, (std::vector<double>{8, 10, 12}));
    // case k = (i_hs n_tp + i_tp) N + j, seed = base + j
    const auto c = st.at(9);  // i_hs 1, i_tp 1, j 1
    EXPECT_EQ(c.hs, 1.8);
    EXPECT_EQ(c.tp, 10);
    EXPECT_EQ(c.seed, st.baseSeed() + 1);
    EXPECT_EQ(st.at(0).seed, static_cast<std::uint64_t>(j1.params[P::seed]));
    EXPECT_EQ(st.base[P::heave_type], static_cast<double>(HeaveType::kJonswap));
    auto message = [&](const OperabilityRequest& r) {
        return test::refusalOf([&] { makeOperabilityStudy(j1.params, j1.events, r); }, "no error");
    };
    rq.hs = "0:20:3";
    EXPECT_EQ(message(rq), "--hs '0:20:3': value 20 is outside the allowed range [0, 10] m");
    rq.hs = "1";
    rq.seeds = 0;
    EXPECT_EQ(message(rq), "--seeds 0: must be in [1, 1000000]");
    rq.seeds = 1;
    rq.criterion = "bit_pp_kN<3";
    EXPECT_EQ(message(rq), "--criterion 'bit_pp_kN<3': expected KPI<=VALUE or KPI>=VALUE");
    // a GUI passes its own field names
    rq.criterion = "bit_pp_kN<=10";
    rq.tp = "40";
    const std::string why = test::refusalOf(
        [&] { makeOperabilityStudy(j1.params, {}, rq, {"Hs", "Tp", "Seeds", "Criterion"}); },
        "no error");
    EXPECT_EQ(why.rfind("Tp '40': value 40 is outside", 0), 0u) << why;
}

}  // namespace
}  // namespace heavelab::study
