// The operable fraction of a site: the share of the time its sea states allow drilling within the
// criterion, from an operability study over the site's scatter diagram.
//   F = sum over cells run and decided of p(cell) * pass(cell)
// A cell is decided when all its seeds have run, or earlier when one seed already fails (a
// worse seed cannot make it pass). Cells not run (p below the minimum probability) and cells not
// yet decided are neither counted as pass nor as fail: they bound F,
//   F_lo = F,  F_hi = F + p(not run) + p(undecided).
#pragma once

#include <cstddef>
#include <vector>

#include "model/study/operability.h"

namespace heavelab::study {

struct OperableFraction {
    double fraction = 0;       // F_lo: sum p over the cells that pass
    double notRun = 0;         // sum p of the cells below the minimum probability
    double undecided = 0;      // sum p of the cells run but not decided (cancelled, still running)
    std::size_t cellsNotRun = 0;
    double upper() const { return fraction + notRun + undecided; }
    bool exact() const { return notRun == 0 && undecided == 0; }
};

// cells: summariseCells of the cases finished so far (any subset, case order).
OperableFraction operableFraction(const OperabilityStudy& study,
                                  const std::vector<CellSummary>& cells);

// 365.25 days a year: the days a fraction of the year stands for.
inline constexpr double kDaysPerYear = 365.25;

}  // namespace heavelab::study
