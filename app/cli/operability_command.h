// `heavelab-cli operability`: JONSWAP runs of one scenario for every (Hs, Tp, seed) of a grid,
// one CSV row per case (--out) and a per-cell summary (mean and worst of a KPI over the seeds,
// pass/fail against --criterion) on stdout. Parallel on -j threads, each case its own
// Simulation, results in case order whatever -j; --shard i/N runs one contiguous block of the
// case list. Conventions (case order, seeds, shards, CSV) in model/study/operability.h and
// model/study/study_file.h; this file is the command's I/O only.
#pragma once

#include "cli_common.h"

namespace heavelab::cli {

Command addOperabilityCommand(CLI::App& app);

}  // namespace heavelab::cli
