// Informational subcommands: `presets` (the preset registry), `params` (the parameter table)
// and `modes` (the linearised modes). The first two print the markdown of docs/parameters.md.
#pragma once

#include "cli_common.h"

namespace heavelab::cli {

Command addPresetsCommand(CLI::App& app);
Command addParamsCommand(CLI::App& app);
Command addModesCommand(CLI::App& app);

}  // namespace heavelab::cli
