// RunStore: the UI's view of the current run — the run record (all signals, every sample,
// float32, read from the record files) plus the markers and the static (t = 0) row. Charts,
// the cursor read-out and the exports read the run only through this class.
// Thread: UI thread only (owned by the SimController; fed by its batches).
#pragma once

#include <QString>

#include <cstdint>
#include <deque>

#include "ui/session/run_record.h"
#include "ui/session/session_types.h"

namespace heavelab::ui {

class RunStore {
public:
    static constexpr std::size_t kMaxMarkers = 200'000;

    explicit RunStore(QString recordDir);

    void apply(const SimBatch& batch);
    void clear();

    std::uint64_t runId() const { return runId_; }
    double dt() const { return dt_; }
    long firstRow() const { return reader_.firstRow(); }
    long rows() const { return reader_.rows(); }       // one past the last readable row
    bool empty() const { return rows() <= firstRow(); }
    double time(long k) const { return static_cast<double>(k) * dt_; }
    double firstTime() const { return time(firstRow()); }
    double lastTime() const { return empty() ? 0.0 : time(rows() - 1); }
    // The row's signals in Sig order (SI), or nullptr outside [firstRow, rows).
    const float* row(long k) const { return reader_.row(k); }
    float value(long k, Sig s) const;
    const SignalRow& staticRow() const { return static_; }
    // First row with time >= t, clamped to [firstRow, rows].
    long lowerBound(double t) const;
    // Row closest to t, clamped into the readable range (rows() if empty).
    long nearest(double t) const;
    const std::deque<Marker>& markers() const { return markers_; }

private:
    QString dir_;
    RecordReader reader_;
    std::uint64_t runId_ = 0;
    double dt_ = 0.005;
    SignalRow static_{};
    std::deque<Marker> markers_;
};

}  // namespace heavelab::ui
