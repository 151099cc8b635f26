// `heavelab-cli sweep`: a one- or two-parameter grid of runs in parallel, one CSV row of
// metrics per case, in case order; --shard splits the case list across jobs or hosts.
// The engine (grid, shards, runner) is model/study/sweep.h; this file is the command's I/O.
#pragma once

#include "cli_common.h"

namespace heavelab::cli {

Command addSweepCommand(CLI::App& app);

}  // namespace heavelab::cli
