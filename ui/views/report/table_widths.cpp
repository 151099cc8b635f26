#include "ui/views/report/table_widths.h"

#include <numeric>

namespace heavelab::ui {

void fitColumnWidths(std::vector<double>& w, double total) {
    if (std::accumulate(w.begin(), w.end(), 0.0) <= total) return;
    std::vector<bool> narrow(w.size(), false);
    double left = total;  // the width the wide columns share
    // a column within an even share of what is left keeps its width; repeat, as fixing one
    // leaves more for the rest
    for (bool changed = true; changed;) {
        changed = false;
        std::size_t wide = 0;
        for (std::size_t i = 0; i < w.size(); ++i) wide += narrow[i] ? 0 : 1;
        if (wide == 0) break;
        const double share = left / static_cast<double>(wide);
        for (std::size_t i = 0; i < w.size(); ++i)
            if (!narrow[i] && w[i] <= share) {
                narrow[i] = true;
                left -= w[i];
                changed = true;
            }
    }
    double wideSum = 0;
    for (std::size_t i = 0; i < w.size(); ++i) wideSum += narrow[i] ? 0.0 : w[i];
    for (std::size_t i = 0; i < w.size(); ++i)
        if (!narrow[i]) w[i] *= left / wideSum;
}

}  // namespace heavelab::ui
