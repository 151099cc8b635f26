#include "ui/session/alarm_latch.h"

namespace heavelab::ui {

void AlarmLatch::update(unsigned active, unsigned raised) {
    for (int i = 0; i < kConsoleAlarmCount; ++i) {
        const unsigned bit = consoleAlarmBit(i);
        auto& s = state_[static_cast<std::size_t>(i)];
        // a new occurrence: active at some sample since the last update, and not already active then
        const bool rose = ((raised | active) & bit) != 0 && (active_ & bit) == 0;
        if (rose) {
            s = LampState::kUnacknowledged;
            ++count_[static_cast<std::size_t>(i)];
        } else if (s == LampState::kAcknowledged && (active & bit) == 0) {
            s = LampState::kOff;
        }
    }
    active_ = active;
}

void AlarmLatch::acknowledge() {
    for (int i = 0; i < kConsoleAlarmCount; ++i) {
        auto& s = state_[static_cast<std::size_t>(i)];
        if (s != LampState::kUnacknowledged) continue;
        s = (active_ & consoleAlarmBit(i)) != 0 ? LampState::kAcknowledged : LampState::kOff;
    }
}

bool AlarmLatch::anyUnacknowledged() const {
    for (LampState s : state_)
        if (s == LampState::kUnacknowledged) return true;
    return false;
}

}  // namespace heavelab::ui
