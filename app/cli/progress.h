// Progress of one run on stderr: a redrawn percentage on a terminal, otherwise one line at
// 25, 50 and 75 % (so logs of batch jobs stay short), nothing when quiet.
#pragma once

#include <string>

namespace heavelab::cli {

class RunProgress {
public:
    RunProgress(std::string label, double tEnd, bool quiet);
    void update(double t);  // simulated time reached, s
    void finish();          // ends the redrawn line
private:
    std::string label_;
    double tEnd_;
    bool quiet_;
    bool terminal_;
    int lastShown_ = -1;  // percent (terminal) or quarter (log) last printed
};

}  // namespace heavelab::cli
