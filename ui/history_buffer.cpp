#include "ui/history_buffer.h"

#include <algorithm>

namespace heavelab::ui {

HistoryBuffer::HistoryBuffer(double span, std::size_t capacity)
    : span_(span), ring_(std::max<std::size_t>(capacity, 2)) {}

void HistoryBuffer::clear() {
    head_ = 0;
    size_ = 0;
    markers_.clear();
}

void HistoryBuffer::append(const std::vector<PlotSample>& samples) {
    const std::size_t cap = ring_.size();
    // only the newest cap samples can survive
    const std::size_t skip = samples.size() > cap ? samples.size() - cap : 0;
    for (std::size_t i = skip; i < samples.size(); ++i) {
        if (size_ == cap) {
            ring_[head_] = samples[i];
            head_ = (head_ + 1) % cap;
        } else {
            ring_[(head_ + size_) % cap] = samples[i];
            ++size_;
        }
    }
    trim();
}

void HistoryBuffer::appendMarkers(const std::vector<Marker>& markers) {
    markers_.insert(markers_.end(), markers.begin(), markers.end());
    trim();
}

void HistoryBuffer::trim() {
    if (empty()) return;
    const double t0 = lastTime() - span_;
    // drop samples older than the span (binary search, then move the head)
    const std::size_t drop = lowerBound(t0);
    if (drop > 0 && drop < size_) {
        head_ = (head_ + drop) % ring_.size();
        size_ -= drop;
    }
    const double tFirst = firstTime();
    while (!markers_.empty() && markers_.front().t < tFirst) markers_.pop_front();
    // markers are sparse; a hard cap keeps a bouncing bit from growing them without bound
    while (markers_.size() > 20'000) markers_.pop_front();
}

std::size_t HistoryBuffer::lowerBound(double t) const {
    std::size_t lo = 0, hi = size_;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if (at(mid).t < t) lo = mid + 1;
        else hi = mid;
    }
    return lo;
}

std::size_t HistoryBuffer::nearest(double t) const {
    if (empty()) return size_;
    const std::size_t i = lowerBound(t);
    if (i == 0) return 0;
    if (i == size_) return size_ - 1;
    return (t - at(i - 1).t <= at(i).t - t) ? i - 1 : i;
}

}  // namespace heavelab::ui
