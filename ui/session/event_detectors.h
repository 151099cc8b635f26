// Chart markers found on the full-rate (200 Hz) signals in the worker.
//   StrokeReversalDetector: an extremum of the stroke x7 - x1, confirmed once the stroke has
//     moved back by more than a small threshold. The hysteresis keeps the short stick phase at
//     each reversal (where d(stroke)/dt chatters around zero) from producing several markers.
//   LiftOffDetector: sample pairs with F_c,k > 0 and F_c,k+1 <= 0, exactly the "liftoffs"
//     definition of the metric, so markers and the KPI count agree.
// Thread: plain value objects; the worker owns its instances.
#pragma once

#include <optional>

#include "ui/session/session_types.h"

namespace heavelab::ui {

class StrokeReversalDetector {
public:
    explicit StrokeReversalDetector(double threshold = 2e-3) : threshold_(threshold) {}
    void reset() { started_ = false; direction_ = 0; }
    // Returns the reversal (at the extremum) confirmed by this sample, if any.
    std::optional<Marker> feed(double t, double stroke);

private:
    double threshold_;  // m
    bool started_ = false;
    int direction_ = 0;  // +1 rising, -1 falling, 0 not yet known
    double extT_ = 0, extV_ = 0;
};

class LiftOffDetector {
public:
    void reset() { hasPrev_ = false; }
    std::optional<Marker> feed(double t, double bitLoad);

private:
    bool hasPrev_ = false;
    double prev_ = 0;
};

}  // namespace heavelab::ui
