#include "cell_table.h"

#include <algorithm>
#include <cstdio>
#include <string>

#include "model/physics/params.h"
#include "text_table.h"

namespace heavelab::cli {
namespace {

std::string g4(const std::optional<double>& v) {
    if (!v) return "-";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", *v);
    return buf;
}

std::string verdict(const study::CellSummary& cell) {
    if (cell.failedRuns != 0) return "FAIL (run failed)";
    const std::string word = cell.pass ? "PASS" : "FAIL";
    if (cell.passingSeeds == 0 || cell.passingSeeds == cell.seeds) return word;
    return word + " (" + std::to_string(cell.passingSeeds) + "/" + std::to_string(cell.seeds) +
           " seeds pass)";
}

}  // namespace

void printCellSummary(std::ostream& out, const std::vector<study::CellSummary>& cells,
                      const study::Criterion& c, const study::OperabilityStudy* scatter) {
    const bool tz = scatter != nullptr && !scatter->tz.empty();
    std::vector<std::string> head{"Hs [m]", "Tp [s]"};
    if (tz) head.emplace_back("Tz [s]");
    if (scatter != nullptr) head.emplace_back("p");
    for (const char* h : {"seeds", " mean", " worst", " spread"})
        head.emplace_back(h[0] == ' ' ? c.kpi + h : std::string(h));
    head.push_back(c.text());
    TextTable t(head);
    std::size_t pass = 0;
    for (const auto& cell : cells) {
        pass += cell.pass ? 1 : 0;
        std::vector<std::string> row{formatValue(cell.hs), g4(cell.tp)};
        if (scatter == nullptr) row[1] = formatValue(cell.tp);
        if (tz) {
            const auto k = static_cast<std::size_t>(
                std::find(scatter->tp.begin(), scatter->tp.end(), cell.tp) - scatter->tp.begin());
            row.push_back(k < scatter->tz.size() ? formatValue(scatter->tz[k]) : "-");
        }
        if (scatter != nullptr) row.push_back(g4(scatter->cellProbability(cell.hs, cell.tp)));
        row.push_back(std::to_string(cell.seeds));
        row.push_back(g4(cell.mean));
        row.push_back(g4(cell.worst));
        row.push_back(g4(cell.spread));
        row.push_back(verdict(cell));
        t.addRow(std::move(row));
    }
    t.print(out);
    out << pass << " of " << cells.size() << " cells pass " << c.text() << " (worst over seeds)\n";
}

}  // namespace heavelab::cli
