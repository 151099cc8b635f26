// RefreshPacer: when the charts redraw. A 25 Hz tick (PlotPanel::kRefreshIntervalMs) draws only
// when something changed: view changes, resets and the moments after a parameter edit at the
// next tick; appended data while following live once it scrolls the picture by kMinScrollPx
// (at 1x with a 60 s window that is ~11 Hz, at 10x and faster every tick), and at most every
// kFastFrameMs when the run scrolls faster than kFastScrollPx a frame (nobody reads single
// frames then: the CPU is left to the model; on a 2-core machine the UI thread and the worker
// share the cores).
// Thread: plain value object (UI thread); times are wall-clock ms of one QElapsedTimer.
#pragma once

#include <cstdint>

namespace heavelab::ui {

class RefreshPacer {
public:
    static constexpr double kMinScrollPx = 1.5;
    static constexpr std::int64_t kPromptPeriodMs = 150;
    static constexpr double kFastScrollPx = 60.0;  // per frame: the run scrolls a screen in < 1 s
    static constexpr std::int64_t kFastFrameMs = 80;

    void markDirty() { dirty_ = viewDirty_ = true; }  // more than appended data changed
    void markData() { dirty_ = true; }                // data appended
    // Draw every tick for kPromptPeriodMs from nowMs (after a parameter edit).
    void drawPromptly(std::int64_t nowMs);
    bool prompt(std::int64_t nowMs) const { return nowMs < promptUntil_; }
    bool dirty() const { return dirty_; }
    // Only appended data to draw, outside the prompt period: the tick asks scrollDue.
    bool onlyScrolling(std::int64_t nowMs) const { return !viewDirty_ && !prompt(nowMs); }
    // Whether data that moves the picture by scrolledPx is drawn at nowMs.
    bool scrollDue(std::int64_t nowMs, double scrolledPx) const;
    double drawnUpTo() const { return drawnLast_; }  // the run's last time at the last frame

    // A frame starts at nowMs: nothing left to draw.
    void drawing(std::int64_t nowMs);
    // The frame draws the run up to lastTime; true if that is newer than the last frame's.
    bool takeData(double lastTime);

private:
    bool dirty_ = true;
    bool viewDirty_ = true;
    double drawnLast_ = 0;
    std::int64_t promptUntil_ = 0;
    std::int64_t lastDrawMs_ = 0;
};

}  // namespace heavelab::ui
