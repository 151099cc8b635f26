// Unit tests of the study engine (model/study): sweep axis SPEC parsing, case order, shards.
#include <gtest/gtest.h>

#include <stdexcept>

#include "model/study/axis.h"
#include "model/study/shard.h"
#include "model/study/sweep.h"

namespace heavelab::study {
namespace {

TEST(SweepGrid, LinearLogAndListSpecs) {
    auto a = parseSweepAxis("k6=1e6:2e6:5");
    EXPECT_EQ(a.spec->key, "k6");
    // shortest round-trip text (std::to_chars)
    EXPECT_EQ(a.values, (std::vector<std::string>{"1e+06", "1250000", "1500000", "1750000",
                                                  "2e+06"}));
    a = parseSweepAxis("k_bs=1e3:1e5:3:log");
    ASSERT_EQ(a.values.size(), 3u);
    EXPECT_EQ(a.values.front(), "1000");
    EXPECT_NEAR(std::stod(a.values[1]), 1e4, 1e-8);
    EXPECT_EQ(a.values.back(), "1e+05");
    a = parseSweepAxis("heave_type=regular, jonswap");
    EXPECT_EQ(a.values, (std::vector<std::string>{"regular", "jonswap"}));
    a = parseSweepAxis("k6=7e5:9e5:1");
    EXPECT_EQ(a.values, (std::vector<std::string>{"7e+05"}));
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

// Issue 7, defect 8: total * i overflowed 64 bits; the slices must stay exact for any i/N.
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
