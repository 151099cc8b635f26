// `heavelab-cli compare`: lanes side by side. Lane A is the --preset/--scenario (with
// --set applied), lanes B, C, ... the --with presets or files. Every lane is an independent
// Simulation on lane A's sea (the heave section of A) and A's run length and metric window, so
// the lanes differ only in the model; a lane's metrics are exactly those of `heavelab-cli run`
// of the same configuration on that sea. Prints each lane's metrics and the
// differences against A (text table, or JSON with --json).
#pragma once

#include "cli_common.h"

namespace heavelab::cli {

Command addCompareCommand(CLI::App& app);

}  // namespace heavelab::cli
