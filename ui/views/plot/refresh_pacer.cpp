#include "ui/views/plot/refresh_pacer.h"

namespace heavelab::ui {

void RefreshPacer::drawPromptly(std::int64_t nowMs) {
    promptUntil_ = nowMs + kPromptPeriodMs;
    markDirty();
}

bool RefreshPacer::scrollDue(std::int64_t nowMs, double scrolledPx) const {
    if (scrolledPx < kMinScrollPx) return false;
    return !(scrolledPx > kFastScrollPx && nowMs - lastDrawMs_ < kFastFrameMs);
}

void RefreshPacer::drawing(std::int64_t nowMs) {
    dirty_ = viewDirty_ = false;
    lastDrawMs_ = nowMs;
}

bool RefreshPacer::takeData(double lastTime) {
    const bool fresh = lastTime != drawnLast_;
    drawnLast_ = lastTime;
    return fresh;
}

}  // namespace heavelab::ui
