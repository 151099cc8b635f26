// The driller's instruments: what a rig shows, computed from the model's signals, next to the
// truth (docs/model.md, section "Training: faults, instruments, scoring").
//
//   hook load            H = T3 (the load below the travelling block), or the rope
//                        load T2 (a dead-line anchor sensor, which also weighs the block) if chosen
//   displayed hook load  H_f: first-order lag  tau H_f' + H_f = H, exact for an input held over
//                        each sample interval:  H_f,k = H_f,k-1 + (1 - exp(-dt/tau)) (H_k - H_f,k-1)
//   zero (off bottom)    H_0 = the hook load with the bit off bottom in the same static state:
//                        the string's buoyant weight as hung, from the static balance with W = 0:
//                        T3 source: H_0 = B (m3 + m4 + m_bs*) g  = T3_bal + W
//                        T2 source: H_0 = H_0(T3) + m2 g         = T2_bal + W
//   WOB indicator        WOB_ind = H_0 - H_f  (equals W at the static equilibrium; it shows the
//                        hook-load swings, not the bit load: paper, "the rope and hook load spikes
//                        are not the WOB")
//   string-load WOB      a downhole string load sensor: the load through the impedance sub plus
//                        the bit's buoyant weight, F_sub + B m_bs g (sub fitted), or F_c (no sub)
//   stroke               s = x7 - x1, bands at fractions of the half stroke stroke_max/2
//                        (the plausibility check warns beyond half the stroke)
//   alarms               stroke limit  |s| >= strokeLimitFraction * stroke_max/2
//                        bit off bottom  F_c <= 0 (true bit load), held for offBottomHold s
//                        rope overload   T2 >= ropeOverloadFactor * T2_bal
// Units SI (N, m, s).
#pragma once

#include "model/physics/model_setup.h"
#include "model/physics/params.h"
#include "model/physics/signals.h"

namespace heavelab {

enum class HookLoadSource { kHookLoadT3, kRopeLoadT2 };

struct InstrumentSettings {
    // 1 s: the order of an electronic weight indicator's display damping (a hydraulic
    // Martin-Decker gauge is damped similarly); short enough to follow a slack-off, long
    // enough to hide the 0.1 Hz heave swings a driller reads through
    double filterTau = 1.0;                 // s, > 0
    HookLoadSource source = HookLoadSource::kHookLoadT3;
    double strokeWarnFraction = 0.7;        // of stroke_max/2: amber band
    double strokeLimitFraction = 0.9;       // of stroke_max/2: red band and alarm
    double ropeOverloadFactor = 1.10;       // x static rope load T2_bal
    double offBottomHold = 1.0;             // s the off-bottom alarm stays on after touch-down
};

enum class StrokeBand { kNormal, kWarning, kLimit };

struct RigAlarms {
    bool strokeLimit = false;
    bool bitOffBottom = false;
    bool ropeOverload = false;
    bool any() const { return strokeLimit || bitOffBottom || ropeOverload; }
};

struct InstrumentReading {
    double t = 0;                 // s
    double hookLoadRaw = 0;       // N, H (unfiltered)
    double hookLoad = 0;          // N, H_f (displayed)
    double hookLoadZero = 0;      // N, H_0
    double wobIndicator = 0;      // N, H_0 - H_f
    double bitLoad = 0;           // N, true F_c
    double stringLoadWob = 0;     // N, downhole sensor (above)
    double wobSetpoint = 0;       // N, wob_setpoint.h
    double stroke = 0;            // m
    double strokeWarn = 0;        // m, band edge (|s| beyond: kWarning)
    double strokeLimit = 0;       // m, band edge (|s| beyond: kLimit)
    StrokeBand strokeBand = StrokeBand::kNormal;
    double ropeLoad = 0;          // N, T2
    double ropeOverloadLimit = 0; // N
    RigAlarms alarms;
};

// Fed sample by sample (on the thread that runs the simulation, or later from a record).
class RigInstruments {
public:
    // Throws std::invalid_argument for filterTau <= 0 or fractions outside (0, 1].
    RigInstruments(const Params& p, const ModelConstants& c, InstrumentSettings s = {});
    // After a live edit or an event (setpoint, stroke, thresholds); the filter state is kept.
    void setParams(const Params& p, const ModelConstants& c);
    // The filter starts at the first sample's value (the instrument was on before the run).
    InstrumentReading update(const Sample& sample);
    void reset();  // forget the filter state and the alarm latch
    const InstrumentSettings& settings() const { return settings_; }

private:
    InstrumentSettings settings_;
    double zero_ = 0, setpoint_ = 0, strokeWarn_ = 0, strokeLimit_ = 0, ropeLimit_ = 0;
    double subWeight_ = 0;  // B m_bs g with the sub, else 0
    bool sub_ = false;
    bool started_ = false;
    double tPrev_ = 0, filtered_ = 0, lastOffBottom_ = -1e300;
};

}  // namespace heavelab
