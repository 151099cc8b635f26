// How a report table's columns share the page: natural widths when they fit; otherwise the
// columns narrower than an even share keep their natural width and only the wide ones are
// narrowed (their text then wraps), in proportion to their natural widths. So a key column
// ("HeaveLab version") is not wrapped because a long value stands beside it.
// Thread: pure function, any thread.
#pragma once

#include <vector>

namespace heavelab::ui {

// Fits natural column widths w (any unit) into total; unchanged when their sum fits.
void fitColumnWidths(std::vector<double>& w, double total);

}  // namespace heavelab::ui
