// `heavelab-cli run`: one simulation to t_end, CSV trajectory and metrics as JSON.
#pragma once

#include "cli_common.h"

namespace heavelab::cli {

Command addRunCommand(CLI::App& app);

}  // namespace heavelab::cli
