// Parameter edits from the UI thread to the worker, coalesced: only the latest value per key
// survives until the worker drains the box at its next tick (a slider drag posts dozens of
// values; the model sees one). Thread-safe: post() on the UI thread, take() on the worker.
#pragma once

#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include "model/params.h"

namespace heavelab::ui {

class EditMailbox {
public:
    void post(P id, double value);
    // Removes and returns all pending edits (key order).
    std::vector<std::pair<P, double>> take();
    bool empty() const;

private:
    mutable std::mutex mutex_;
    std::map<P, double> pending_;
};

}  // namespace heavelab::ui
