// What the driller's console shows, as value types that cross the worker/UI boundary
// (queued, copied) and that a replay computes the same way from a session's record:
//   ConsoleReading — the rig's instruments at one time (hook load, WOB indicator as a rig
//                    computes it, the true bit load, the string load sensor with the sub, stroke,
//                    rope load, active alarms);
//   ConsoleSetup   — what does not change sample by sample (setpoint, limits, switches);
//   ScoreSnapshot  — the scorer's current score and breakdown;
//   ConsoleReport  — all three, ~10 Hz from the worker (lane A, the trainee's rig).
// Values are SI (N, m, s). The physics and the instruments are the model's (rig_instruments.h,
// scoring.h); the console widgets only display these numbers.
#pragma once

#include <QMetaType>
#include <QString>

#include <cstdint>
#include <limits>
#include <vector>

#include "model/training/console_actions.h"

namespace heavelab::ui {

// Alarm lamps of the console, bit flags.
enum ConsoleAlarm : unsigned {
    kAlarmStrokeLimit = 1u << 0,   // compensator stroke in its end band
    kAlarmBitOffBottom = 1u << 1,  // bit lifted off (bit load zero)
    kAlarmRopeOverload = 1u << 2,  // rope load above its limit
};
inline constexpr int kConsoleAlarmCount = 3;
inline constexpr unsigned consoleAlarmBit(int i) { return 1u << static_cast<unsigned>(i); }

struct ConsoleReading {
    double t = 0;
    double hookLoad = 0;       // N: what the deadline anchor / hook-load cell reads
    double wobIndicator = 0;   // N: the rig's WOB indicator (zeroed off bottom minus hook load, filtered)
    double bitLoad = 0;        // N: the true bit load F_c (the simulator knows it; a rig does not)
    double stringSensor = std::numeric_limits<double>::quiet_NaN();  // N: string load sensor (sub fitted), else NaN
    double stroke = 0;         // m: compensator stroke x7 - x1
    double ropeLoad = 0;       // N
    unsigned alarms = 0;       // ConsoleAlarm bits active at t
};

struct ConsoleSetup {
    double wobSetpoint = 0;    // N
    double wobBand = 0;        // N: half width of the band the scorer counts as "on target"
    double strokeMax = 0;      // m: usable stroke (symmetric about mid, +-)
    double strokeWarn = 0;     // m: |stroke| from which the stroke is in its amber band
    double strokeAlarm = 0;    // m: |stroke| from which the stroke-limit alarm sounds (red band)
    double ropeLimit = 0;      // N: rope overload alarm limit
    double hookLoadMax = 0;    // N: full scale of the hook-load gauge
    bool activeOn = false;
    bool subFitted = false;
};

struct ScoreLine {
    QString name;              // rule name, as in the CLI's JSON
    double value = 0;          // the measured quantity (rule's unit)
    QString unit;
    double points = 0;         // points earned
    double maxPoints = 0;      // the rule's weight
};

struct ScoreSnapshot {
    bool valid = false;        // false: no scoring for this run
    double t = 0;
    double score = 0;          // 0..100
    std::vector<ScoreLine> rules;
    bool final = false;        // the run stopped (stop time / pause at t_end)
    bool exerciseOver = false; // the exercise reached its t_end (final too)
};

struct ConsoleReport {
    std::uint64_t runId = 0;
    ConsoleReading now;
    unsigned raised = 0;       // ConsoleAlarm bits that were active at any sample since the last report
    ConsoleSetup setup;
    ScoreSnapshot score;
};

// A trainee action from the console, applied by the worker as an exactly timed event of the run
// (the model's rules: model/training/console_actions.h).
using ConsoleActionKind = heavelab::ConsoleActionKind;
using ConsoleAction = heavelab::ConsoleAction;

}  // namespace heavelab::ui

Q_DECLARE_METATYPE(heavelab::ui::ConsoleReport)
