// The per-cell table of an operability study as `heavelab-cli operability` and `merge` print
// it: Hs, Tp, seeds, KPI mean and worst (%.4g), PASS/FAIL, then a count line.
#pragma once

#include <ostream>
#include <vector>

#include "model/study/operability.h"

namespace heavelab::cli {

void printCellSummary(std::ostream& out, const std::vector<study::CellSummary>& cells,
                      const study::Criterion& c);

}  // namespace heavelab::cli
