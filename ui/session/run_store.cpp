#include "ui/session/run_store.h"

#include <algorithm>
#include <cmath>

namespace heavelab::ui {

RunStore::RunStore(QString recordDir) : dir_(std::move(recordDir)) {}

void RunStore::clear() {
    reader_.close();
    runId_ = 0;
    markers_.clear();
}

void RunStore::apply(const SimBatch& b) {
    if (b.runId != runId_) {
        reader_.open(dir_, b.runId);
        runId_ = b.runId;
        dt_ = b.dt;
        markers_.clear();
    }
    static_ = b.staticRow;
    reader_.setExtent(b.firstRow, b.rows);
    markers_.insert(markers_.end(), b.markers.begin(), b.markers.end());
    const double t0 = firstTime();
    while (!markers_.empty() && (markers_.front().t < t0 || markers_.size() > kMaxMarkers))
        markers_.pop_front();
}

float RunStore::value(long k, Sig s) const {
    const float* r = row(k);
    return r != nullptr ? r[static_cast<std::size_t>(s)] : 0.0f;
}

long RunStore::lowerBound(double t) const {
    const double k = std::ceil(t / dt_ - 1e-9);
    if (!(k > static_cast<double>(firstRow()))) return firstRow();
    if (k >= static_cast<double>(rows())) return rows();
    return static_cast<long>(k);
}

long RunStore::nearest(double t) const {
    if (empty()) return rows();
    const double k = std::round(t / dt_);
    return static_cast<long>(std::clamp(k, static_cast<double>(firstRow()), static_cast<double>(rows() - 1)));
}

}  // namespace heavelab::ui
