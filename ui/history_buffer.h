// HistoryBuffer: the UI's bounded, time-ordered ring of recent samples and markers (the part of
// the run that can be shown, zoomed and read under the cursor). Full 200 Hz resolution over
// the last kDefaultSpan seconds; older samples are overwritten, so memory is flat however long
// the run lasts (about 9 MB). The whole run is in the worker's CSV spool, not here.
// Thread: UI thread only.
#pragma once

#include <cstddef>
#include <deque>
#include <vector>

#include "ui/sim_types.h"

namespace heavelab::ui {

class HistoryBuffer {
public:
    static constexpr double kDefaultSpan = 600.0;            // s
    static constexpr std::size_t kDefaultCapacity = 125'000; // 600 s at 200 Hz plus margin

    explicit HistoryBuffer(double span = kDefaultSpan, std::size_t capacity = kDefaultCapacity);

    void clear();
    void append(const std::vector<PlotSample>& samples);
    void appendMarkers(const std::vector<Marker>& markers);

    std::size_t size() const { return size_; }
    bool empty() const { return size_ == 0; }
    std::size_t capacity() const { return ring_.size(); }
    double span() const { return span_; }
    // i = 0 is the oldest sample kept.
    const PlotSample& at(std::size_t i) const { return ring_[(head_ + i) % ring_.size()]; }
    const PlotSample& back() const { return at(size_ - 1); }
    double firstTime() const { return empty() ? 0.0 : at(0).t; }
    double lastTime() const { return empty() ? 0.0 : back().t; }
    // First index with at(i).t >= t (size() if none).
    std::size_t lowerBound(double t) const;
    // Index of the sample closest in time to t; size() if empty.
    std::size_t nearest(double t) const;

    const std::deque<Marker>& markers() const { return markers_; }

private:
    void trim();

    double span_;
    std::vector<PlotSample> ring_;
    std::size_t head_ = 0;  // index of the oldest sample in ring_
    std::size_t size_ = 0;
    std::deque<Marker> markers_;
};

}  // namespace heavelab::ui
