#include "cell_table.h"

#include <cstdio>

#include "model/physics/params.h"
#include "text_table.h"

namespace heavelab::cli {

void printCellSummary(std::ostream& out, const std::vector<study::CellSummary>& cells,
                      const study::Criterion& c) {
    TextTable t({"Hs [m]", "Tp [s]", "seeds", c.kpi + " mean", c.kpi + " worst", c.text()});
    std::size_t pass = 0;
    for (const auto& cell : cells) {
        char mean[32] = "-", worst[32] = "-";
        if (cell.mean) std::snprintf(mean, sizeof mean, "%.4g", *cell.mean);
        if (cell.worst) std::snprintf(worst, sizeof worst, "%.4g", *cell.worst);
        pass += cell.pass ? 1 : 0;
        t.addRow({formatValue(cell.hs), formatValue(cell.tp), std::to_string(cell.seeds), mean,
                  worst,
                  cell.failedRuns != 0 ? "FAIL (run failed)"
                  : cell.pass          ? "PASS"
                                       : "FAIL"});
    }
    t.print(out);
    out << pass << " of " << cells.size() << " cells pass " << c.text() << " (worst over seeds)\n";
}

}  // namespace heavelab::cli
