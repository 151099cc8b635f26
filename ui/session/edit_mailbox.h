// Parameter edits from the UI thread to the worker, coalesced: only the latest value per lane
// and key survives until the worker drains the box at its next tick (a slider drag posts dozens
// of values; the model sees one). Thread-safe: post() on the UI thread, take() on the worker.
#pragma once

#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "model/physics/params.h"

namespace heavelab::ui {

struct ParamEdit {
    int lane = 0;  // 0 = A, 1 = B, 2 = C
    P id = P::g;
    double value = 0;
};

class EditMailbox {
public:
    void post(int lane, P id, double value);
    void post(P id, double value) { post(0, id, value); }
    // Removes and returns all pending edits (lane, then key order).
    std::vector<ParamEdit> take();
    bool empty() const;

private:
    mutable std::mutex mutex_;
    std::map<std::pair<int, P>, double> pending_;
};

}  // namespace heavelab::ui
