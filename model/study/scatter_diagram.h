// A site's wave scatter diagram: how often each sea state (Hs, Tp) or (Hs, Tz) occurs.
// CSV (docs/scenario-format.md, "Scatter diagram"): lines starting with '#' are comments; the
// first row is a label cell, "Hs\Tp" or "Hs\Tz", then the period bin centres (s); each further
// row is an Hs bin centre (m) then the occurrences of its cells (counts or probabilities, >= 0).
//   p(i, j) = n(i, j) / sum n   (whatever the cells hold: counts, or probabilities rounded to a
//   few decimals; normalised() says whether the sum differed from 1)
// A Tz column is run as the JONSWAP peak period of the same spectrum (DNV-RP-C205, 3.5.5.5):
//   Tz / Tp = 0.6673 + 0.05037 gamma - 0.006230 gamma^2 + 0.0003341 gamma^3,  1 <= gamma < 7.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace heavelab::study {

enum class ScatterPeriod { kTp, kTz };

struct ScatterDiagram {
    std::string name;  // the file it came from (messages, reports)
    ScatterPeriod period = ScatterPeriod::kTp;
    std::vector<double> hs;          // m, row bin centres, as read
    std::vector<double> periods;     // s, column bin centres (Tp or Tz, as stated)
    std::vector<double> occurrence;  // row-major hs x periods, as read
    double total = 0;                // sum of occurrence (> 0)

    double probability(std::size_t row, std::size_t col) const {
        return occurrence[row * periods.size() + col] / total;
    }
    bool normalised() const;  // total differs from 1 (beyond 1e-12): the cells were divided by it
    const char* periodName() const { return period == ScatterPeriod::kTz ? "Tz" : "Tp"; }
};

// Parses the CSV text; throws std::invalid_argument "<name>: line N: ..." naming what is wrong
// (label cell, a non-number, a negative or non-finite cell, a ragged row, no cells, sum 0).
ScatterDiagram parseScatterDiagram(const std::string& text, const std::string& name);
// Reads and parses a file; a missing or unreadable file is the same one-line error.
ScatterDiagram loadScatterDiagram(const std::string& path);

// Tp of a JONSWAP spectrum whose mean zero-crossing period is tz (s), DNV-RP-C205 ratio above.
double tpFromTz(double tz, double gamma);

}  // namespace heavelab::study
