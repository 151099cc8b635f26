// `heavelab-cli freq`: frequency response of the small-signal model (model/analysis/linear_model.h,
// frequency_response.h) from one input (heave or seal_force) to every
// output, as a text table, JSON or CSV. --f takes a list f1,f2,... or a grid a:b:n[:log] in Hz.
#pragma once

#include <string>
#include <vector>

#include "cli_common.h"

namespace heavelab::cli {

// Allowed frequency range of --f, Hz (exclusive lower bound), and the grid-size limit.
inline constexpr double kFreqMaxHz = 1000.0;
inline constexpr long kFreqMaxCount = 100000;

// Parses --f ("f1,f2,..." or "a:b:n", "a:b:n:lin", "a:b:n:log"); throws CliError(kBadInput)
// naming --f, the offending text and the allowed range.
std::vector<double> parseFrequencies(const std::string& text);

Command addFreqCommand(CLI::App& app);

}  // namespace heavelab::cli
