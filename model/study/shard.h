// Shards of a study's case list, shared by sweeps and operability studies: shard i of N
// (1 <= i <= N) holds the contiguous block
//   [ floor(T (i-1) / N), floor(T i / N) )    of the T cases (0-based case indices),
// computed exactly in 128-bit integers for every valid i/N, so the shards in order are the
// unsharded case list, each case exactly once.
#pragma once

#include <cstddef>
#include <string>

namespace heavelab::study {

struct Shard {
    long index = 1;  // 1-based
    long count = 1;
};

struct CaseRange {
    std::size_t begin = 0;
    std::size_t end = 0;  // exclusive
    std::size_t size() const { return end - begin; }
};

// "i/N" with whole numbers 1 <= i <= N. Throws std::invalid_argument
// "<field> '<text>': expected i/N with 1 <= i <= N (whole numbers)".
Shard parseShard(const std::string& text, const std::string& field = "--shard");
// The block of shard `shard` among `total` cases.
CaseRange shardRange(std::size_t total, Shard shard);
// "i/N"
std::string shardText(Shard shard);
// The fewest shards of at most `casesPerShard` cases each that hold `total` cases:
// N = ceil(total / casesPerShard), at least 1. Blocks of shardRange(total, {i, N}) then hold at
// most ceil(total / N) <= casesPerShard cases. Throws std::invalid_argument naming `field` when
// casesPerShard is 0.
long shardCountFor(std::size_t total, std::size_t casesPerShard,
                   const std::string& field = "--count-shards");

}  // namespace heavelab::study
