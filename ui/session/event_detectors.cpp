#include "ui/session/event_detectors.h"

namespace heavelab::ui {

std::optional<Marker> StrokeReversalDetector::feed(double t, double stroke) {
    if (!started_) {
        started_ = true;
        extT_ = t;
        extV_ = stroke;
        return std::nullopt;
    }
    if (direction_ == 0) {
        if (stroke > extV_ + threshold_) direction_ = +1;
        else if (stroke < extV_ - threshold_) direction_ = -1;
        else return std::nullopt;
        extT_ = t;
        extV_ = stroke;
        return std::nullopt;
    }
    // still moving the same way: the extremum advances
    if ((direction_ > 0 && stroke >= extV_) || (direction_ < 0 && stroke <= extV_)) {
        extT_ = t;
        extV_ = stroke;
        return std::nullopt;
    }
    // moved back far enough: the extremum was a reversal
    if ((direction_ > 0 && extV_ - stroke > threshold_) ||
        (direction_ < 0 && stroke - extV_ > threshold_)) {
        const Marker m{extT_, extV_, MarkerKind::kStrokeReversal, {}, {}};
        direction_ = -direction_;
        extT_ = t;
        extV_ = stroke;
        return m;
    }
    return std::nullopt;
}

std::optional<Marker> LiftOffDetector::feed(double t, double bitLoad) {
    const bool lift = hasPrev_ && prev_ > 0.0 && bitLoad <= 0.0;
    hasPrev_ = true;
    prev_ = bitLoad;
    if (lift) return Marker{t, 0.0, MarkerKind::kLiftOff, {}, {}};
    return std::nullopt;
}

}  // namespace heavelab::ui
