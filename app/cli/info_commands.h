// Informational subcommands: `presets`, `params` (the parameter table) and `modes` (spec 14).
#pragma once

#include "cli_common.h"

namespace heavelab::cli {

Command addPresetsCommand(CLI::App& app);
Command addParamsCommand(CLI::App& app);
Command addModesCommand(CLI::App& app);

}  // namespace heavelab::cli
