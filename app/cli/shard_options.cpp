#include "shard_options.h"

#include <iostream>
#include <stdexcept>

#include "cli_common.h"
#include "model/study/shard.h"

namespace heavelab::cli {

void addCountShardsOption(CLI::App& sub, std::optional<std::size_t>& casesPerShard) {
    sub.add_option("--count-shards", casesPerShard,
                   "Print how many shards of at most K cases the study makes (the N of "
                   "--shard i/N, e.g. a cluster job array's size), then exit without running")
        ->check(CLI::Range(std::size_t{1}, std::size_t{1} << 40))
        ->type_name("K");
}

void printShardCount(std::size_t totalCases, std::size_t casesPerShard) {
    try {
        std::cout << study::shardCountFor(totalCases, casesPerShard) << '\n' << std::flush;
    } catch (const std::invalid_argument& e) {
        throw CliError(ExitCode::kBadInput, e.what());
    }
    if (!std::cout) throw CliError(ExitCode::kIo, "cannot write the shard count to stdout");
}

}  // namespace heavelab::cli
