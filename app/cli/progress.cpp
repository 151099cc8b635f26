#include "progress.h"

#include <cstdio>

#include "cli_common.h"

namespace heavelab::cli {

RunProgress::RunProgress(std::string label, double tEnd, bool quiet)
    : label_(std::move(label)), tEnd_(tEnd), quiet_(quiet), terminal_(stderrIsTerminal()) {}

void RunProgress::update(double t) {
    if (quiet_ || tEnd_ <= 0) return;
    const int pct = static_cast<int>(100.0 * t / tEnd_ + 1e-9);
    if (terminal_) {
        if (pct == lastShown_) return;
        std::fprintf(stderr, "\r%s: %3d %%  t = %.1f / %g s", label_.c_str(), pct, t, tEnd_);
        std::fflush(stderr);
        lastShown_ = pct;
        return;
    }
    const int quarter = pct / 25;
    if (quarter > lastShown_ && quarter >= 1 && quarter <= 3) {
        std::fprintf(stderr, "%s: %d %% (t = %g of %g s)\n", label_.c_str(), quarter * 25, t, tEnd_);
        std::fflush(stderr);
    }
    if (quarter > lastShown_) lastShown_ = quarter;
}

void RunProgress::finish() {
    if (quiet_ || !terminal_ || lastShown_ < 0) return;
    std::fputc('\n', stderr);
    lastShown_ = -1;
}

}  // namespace heavelab::cli
