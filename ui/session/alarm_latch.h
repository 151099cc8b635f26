// AlarmLatch: the latching of the console's alarm lamps (the usual annunciator sequence, ISA-18.1
// "ring back" omitted): an alarm that sounds latches the lamp until the driller acknowledges it,
// even if the condition has cleared — so a one-sample rope-load spike between two console
// refreshes is still seen.
//   off  --raised-->  unacknowledged (flashing)  --acknowledge-->  acknowledged (steady while
//   active)  --cleared-->  off;  unacknowledged and cleared stays flashing until acknowledged.
// Qt-free; UI thread.
#pragma once

#include <array>

#include "ui/session/console_types.h"

namespace heavelab::ui {

enum class LampState { kOff, kUnacknowledged, kAcknowledged };

class AlarmLatch {
public:
    // active: bits active now; raised: bits active at any moment since the last update
    void update(unsigned active, unsigned raised);
    void acknowledge();
    void clear() { *this = AlarmLatch(); }
    LampState state(int alarm) const { return state_[static_cast<std::size_t>(alarm)]; }
    bool anyUnacknowledged() const;
    int count(int alarm) const { return count_[static_cast<std::size_t>(alarm)]; }  // times raised

private:
    std::array<LampState, kConsoleAlarmCount> state_{};
    std::array<int, kConsoleAlarmCount> count_{};
    unsigned active_ = 0;
};

}  // namespace heavelab::ui
