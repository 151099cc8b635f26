// The per-cell table of an operability study as `heavelab-cli operability` and `merge` print
// it: Hs, Tp (and Tz, p for a scatter diagram), seeds, KPI mean, worst and spread over the seeds
// (%.4g), PASS/FAIL with the passing seeds when they disagree, then a count line.
#pragma once

#include <ostream>
#include <vector>

#include "model/study/operability.h"

namespace heavelab::cli {

// scatter: the study when it comes from a scatter diagram (adds its Tz and p columns).
void printCellSummary(std::ostream& out, const std::vector<study::CellSummary>& cells,
                      const study::Criterion& c, const study::OperabilityStudy* scatter = nullptr);

}  // namespace heavelab::cli
