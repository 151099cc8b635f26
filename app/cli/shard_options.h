// Sizing a sharded study (sweep, operability) before submitting it to a cluster: the option
// --count-shards K prints how many shards of at most K cases the study makes, and runs nothing.
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <optional>

namespace heavelab::cli {

void addCountShardsOption(CLI::App& sub, std::optional<std::size_t>& casesPerShard);
// One line on stdout: the number of shards, N = ceil(total / casesPerShard), at least 1.
void printShardCount(std::size_t totalCases, std::size_t casesPerShard);

}  // namespace heavelab::cli
