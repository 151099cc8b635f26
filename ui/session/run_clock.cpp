// The live run's pacing clock and real-time factor (rules in run_clock.h).
#include "ui/session/run_clock.h"

#include <algorithm>

namespace heavelab::ui {

double gridFloor(double t, double dt) { return std::floor(t / dt + 1e-9) * dt; }

void RunClock::setSpeed(double speed, double simTime) {
    speed_ = speed > 0 ? speed : 1.0;
    targetTime_ = simTime;
}

void RunClock::setStopTime(double t) { stopTime_ = t > 0 ? t : std::numeric_limits<double>::infinity(); }

void RunClock::setEndTime(double t) { endTime_ = t > 0 ? t : std::numeric_limits<double>::infinity(); }

void RunClock::start(double simTime, double dt, std::int64_t nowNs) {
    if (simTime >= stopTime_ - 0.5 * dt) stopTime_ = std::numeric_limits<double>::infinity();
    targetTime_ = simTime;
    lastTickNs_ = nowNs;
    rtfWallNs_ = nowNs;
    rtfSimTime_ = simTime;
}

void RunClock::rearm(double simTime, std::int64_t nowNs) {
    targetTime_ = simTime;
    rtfWallNs_ = nowNs;
    rtfSimTime_ = simTime;
}

RunClock::Tick RunClock::beginTick(std::int64_t nowNs) {
    const double wallDt = std::min(static_cast<double>(nowNs - lastTickNs_) * 1e-9, kMaxWallStep);
    lastTickNs_ = nowNs;
    const double target = fastest() ? effectiveStop() : targetTime_ + speed_ * wallDt;
    return {std::min(target, effectiveStop()), nowNs + (fastest() ? kMaxTickBudgetNs : kTickBudgetNs)};
}

void RunClock::endTick(const Tick& tick, double simTime, double dt) {
    const bool behind = tick.target - simTime > dt;
    targetTime_ = (fastest() || behind) ? simTime : tick.target;
}

void RunClock::measure(double simTime, std::int64_t nowNs) {
    const std::int64_t period = simTime - rtfSimTime_ < 1.0 && rtf_ == 0 ? kFirstRtfPeriodNs : kRtfPeriodNs;
    if (nowNs - rtfWallNs_ < period) return;
    const double ds = simTime - rtfSimTime_;
    if (ds > 0) rtf_ = ds / (static_cast<double>(nowNs - rtfWallNs_) * 1e-9);
    rtfWallNs_ = nowNs;
    rtfSimTime_ = simTime;
}

double RunClock::stepTarget(double simTime, double dt) const {
    return gridFloor(std::min(simTime + std::max(kStepSeconds, dt), effectiveStop()), dt);
}

}  // namespace heavelab::ui
