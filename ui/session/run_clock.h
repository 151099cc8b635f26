// RunClock: the pacing of the live run and its measured real-time factor (plain C++, no Qt, so
// it is tested without a thread or a timer).
//
// Paced: every tick the run should advance by speed * wall dt (wall dt capped at kMaxWallStep,
// so a stall is not caught up), to at most the stop time. The clock keeps the sub-sample
// remainder between ticks; if the CPU budget stopped the run more than one output interval
// short, the deficit is dropped instead of raced for later. As fast as possible (speed = +inf):
// straight to the stop time, the budget per tick bounds the work.
//
// Real-time factor = simulated s / wall s, measured over kRtfPeriodNs (kFirstRtfPeriodNs until
// the first figure after a (re)start exists, so one shows up soon).
//
// Stop time: +inf = never (kNoStopTime); the run pauses when it is within half an output interval
// of it. End time: an exercise's t_end, beyond which the run never goes (+inf: a plain scenario,
// open-ended); the run pauses at the earlier of the two. Times are s, wall clock ns.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace heavelab::ui {

// The output grid point at or below t (the model emits samples t_k = k dt <= t).
double gridFloor(double t, double dt);

class RunClock {
public:
    static constexpr std::int64_t kTickIntervalMs = 15;
    static constexpr std::int64_t kTickBudgetNs = 12'000'000;     // paced speeds: CPU cap per tick
    static constexpr std::int64_t kMaxTickBudgetNs = 15'000'000;  // as fast as possible
    static constexpr double kStepSeconds = 0.1;                   // "Step" advances this much
    static constexpr double kMaxWallStep = 0.1;                   // s of wall time per tick at most
    static constexpr std::int64_t kRtfPeriodNs = 500'000'000;
    static constexpr std::int64_t kFirstRtfPeriodNs = 100'000'000;

    struct Tick {
        double target = 0;          // s: where the run should get to in this tick
        std::int64_t deadlineNs = 0;  // wall clock at which the tick gives up
    };

    double speed() const { return speed_; }
    double stopTime() const { return stopTime_; }
    double endTime() const { return endTime_; }
    double effectiveStop() const { return std::min(stopTime_, endTime_); }
    double realTimeFactor() const { return rtf_; }
    bool fastest() const { return std::isinf(speed_); }
    int intervalMs() const { return fastest() ? 0 : static_cast<int>(kTickIntervalMs); }

    // speed <= 0 means 1; the paced clock continues from simTime
    void setSpeed(double speed, double simTime);
    void setStopTime(double t);  // t <= 0: never
    void setEndTime(double t);   // t <= 0 or +inf: none
    // Running from simTime: a stop time already reached is cleared.
    void start(double simTime, double dt, std::int64_t nowNs);
    // The run continues from simTime (t = 0 after a restart, a snapshot's time after backtrack).
    void rearm(double simTime, std::int64_t nowNs);

    Tick beginTick(std::int64_t nowNs);
    // After advancing towards tick.target to simTime: keep the remainder or drop the deficit.
    void endTick(const Tick& tick, double simTime, double dt);
    void measure(double simTime, std::int64_t nowNs);

    bool atStop(double simTime, double dt) const { return simTime >= effectiveStop() - 0.5 * dt; }
    bool atEnd(double simTime, double dt) const { return simTime >= endTime_ - 0.5 * dt; }
    // "Step": kStepSeconds (at least one output interval) on, not beyond the stop time.
    double stepTarget(double simTime, double dt) const;

private:
    double speed_ = 1.0;
    double stopTime_ = std::numeric_limits<double>::infinity();
    double endTime_ = std::numeric_limits<double>::infinity();
    double targetTime_ = 0;  // s: where the paced run should be now
    std::int64_t lastTickNs_ = 0;
    std::int64_t rtfWallNs_ = 0;
    double rtfSimTime_ = 0;
    double rtf_ = 0;
};

}  // namespace heavelab::ui
