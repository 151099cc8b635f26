// Output signals (docs/model.md, "Output signals and metrics"), evaluated from a state at one output time.
//   bit load F_c (3.5), wire-rope load T2 = k2(x7-x9) + c2(x8-x10), stroke s_c = x7 - x1,
//   actuator force F_act = active_on*k_h(x1 + x5 - x7), section tensions T3 (hook load), T4,
//   sub closure z = x15 - x13 and sub force F_sub, air force F_air and pressure p = F_air/A1.
// All in SI units (N, m, Pa); displays convert to kN / mm / MPa.
#pragma once

#include "model/physics/state.h"

namespace heavelab {

struct ScenarioEvent;  // events.h

struct Signals {
    double bitLoad = 0;      // F_c, N (weight on bit, >= 0)
    double bitPos = 0;       // x_b, m
    double bitVel = 0;       // v_b, m/s
    double ropeLoad = 0;     // T2, N
    double stroke = 0;       // x7 - x1, m
    double actForce = 0;     // F_act, N
    double hookLoad = 0;     // T3, N
    double lowerTension = 0; // T4, N
    double subZ = 0;         // x15 - x13, m (0 without sub)
    double subForce = 0;     // F_sub, N (0 without sub)
    double airForce = 0;     // F_air, N
    double airPressure = 0;  // F_air / A1, Pa
    double heave = 0;        // x1, m
    double comp = 0;         // x7, m
    double block = 0;        // x9, m
    double upper = 0;        // x11, m
    double lower = 0;        // x13, m
    double sub = 0;          // x15, m (0 without sub)
};

// One output sample: time, full state and the derived signals.
struct Sample {
    double t = 0;
    StateArray x{};
    Signals s;
};

// Bit contact event located by a CVODE root function.
struct ContactEvent {
    enum class Kind { kLiftOff, kTouchDown };
    double t = 0;
    Kind kind = Kind::kLiftOff;
};

// Receives output samples in time order. Called on the thread that calls advanceTo().
class SampleSink {
public:
    virtual ~SampleSink() = default;
    virtual void onSample(const Sample& sample) = 0;
    virtual void onEvent(const ContactEvent& /*event*/) {}
    // A timed event (events.h) was applied at time t (s); called before the sample at or after t.
    virtual void onScheduledEvent(const ScenarioEvent& /*event*/, double /*t*/) {}
};

}  // namespace heavelab
