// The `signals` and `faults` subcommands: the model's output-signal table and the named-fault
// table as text or markdown (the markdown is docs/signals-and-faults.md).
#pragma once

#include "cli_common.h"

namespace heavelab::cli {

Command addSignalsCommand(CLI::App& app);
Command addFaultsCommand(CLI::App& app);

}  // namespace heavelab::cli
