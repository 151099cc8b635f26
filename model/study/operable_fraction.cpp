// Operable fraction of a scatter-diagram study with its bounds; formula in operable_fraction.h.
#include "model/study/operable_fraction.h"

namespace heavelab::study {

OperableFraction operableFraction(const OperabilityStudy& st, const std::vector<CellSummary>& cells) {
    OperableFraction f;
    double decided = 0;
    for (const auto& c : cells) {
        const double p = st.cellProbability(c.hs, c.tp);
        const bool complete = c.seeds == static_cast<std::size_t>(st.seeds);
        const bool failed = c.failedRuns > 0 || c.passingSeeds < c.seeds - c.failedRuns;
        if (complete && c.pass) f.fraction += p;
        if (complete || failed) decided += p;
    }
    double run = 0;
    if (st.fromScatter()) {
        std::size_t next = 0;  // runCells ascend
        for (std::size_t cell = 0; cell < st.probability.size(); ++cell) {
            const double p = st.probability[cell];
            if (next < st.runCells.size() && st.runCells[next] == cell) {
                run += p;
                ++next;
            } else if (p > 0) {
                f.notRun += p;
                ++f.cellsNotRun;
            }
        }
    } else {
        run = 1.0;
    }
    f.undecided = run - decided;
    if (f.undecided < 1e-12) f.undecided = 0;  // the same p summed in another order
    return f;
}

}  // namespace heavelab::study
