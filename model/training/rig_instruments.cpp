// The driller's instruments: hook load with display lag, WOB indicator zeroed off bottom,
// stroke bands and alarms (formulas in rig_instruments.h).
#include "model/training/rig_instruments.h"

#include <cmath>
#include <stdexcept>

#include "model/training/wob_setpoint.h"

namespace heavelab {

RigInstruments::RigInstruments(const Params& p, const ModelConstants& c, InstrumentSettings s)
    : settings_(s) {
    if (!(s.filterTau > 0.0) || !std::isfinite(s.filterTau))
        throw std::invalid_argument("instrument filter time constant must be > 0 s");
    for (double f : {s.strokeWarnFraction, s.strokeLimitFraction})
        if (!(f > 0.0 && f <= 1.0))
            throw std::invalid_argument("stroke band fractions must lie in (0, 1] of stroke_max/2");
    if (!(s.ropeOverloadFactor > 0.0))
        throw std::invalid_argument("rope overload factor must be > 0");
    if (!(s.offBottomHold >= 0.0))
        throw std::invalid_argument("off-bottom alarm hold must be >= 0 s");
    setParams(p, c);
}

void RigInstruments::setParams(const Params& p, const ModelConstants& c) {
    // the static balance with W = 0: the string hangs with its buoyant weight, T3 = T3_bal + W
    const double zeroT3 = c.bal.T3 + c.W;
    zero_ = settings_.source == HookLoadSource::kHookLoadT3 ? zeroT3 : zeroT3 + c.m2 * c.g;
    setpoint_ = wobSetpoint(p, c);
    const double half = 0.5 * c.strokeMax;
    strokeWarn_ = settings_.strokeWarnFraction * half;
    strokeLimit_ = settings_.strokeLimitFraction * half;
    ropeLimit_ = settings_.ropeOverloadFactor * c.bal.T2;
    sub_ = c.sub;
    subWeight_ = c.sub ? c.B * c.mbs * c.g : 0.0;
}

void RigInstruments::reset() {
    started_ = false;
    lastOffBottom_ = -1e300;
}

InstrumentReading RigInstruments::update(const Sample& smp) {
    const Signals& s = smp.s;
    InstrumentReading r;
    r.t = smp.t;
    r.hookLoadRaw = settings_.source == HookLoadSource::kHookLoadT3 ? s.hookLoad : s.ropeLoad;
    if (!started_) {
        filtered_ = r.hookLoadRaw;
        started_ = true;
    } else {
        // exact for an input held over (t_prev, t]: tau y' + y = u
        const double a = -std::expm1(-(smp.t - tPrev_) / settings_.filterTau);
        filtered_ += a * (r.hookLoadRaw - filtered_);
    }
    tPrev_ = smp.t;
    r.hookLoad = filtered_;
    r.hookLoadZero = zero_;
    r.wobIndicator = zero_ - filtered_;
    r.bitLoad = s.bitLoad;
    r.stringLoadWob = sub_ ? s.subForce + subWeight_ : s.bitLoad;
    r.wobSetpoint = setpoint_;
    r.stroke = s.stroke;
    r.strokeWarn = strokeWarn_;
    r.strokeLimit = strokeLimit_;
    const double as = std::abs(s.stroke);
    r.strokeBand = as >= strokeLimit_ ? StrokeBand::kLimit
                   : as >= strokeWarn_ ? StrokeBand::kWarning
                                       : StrokeBand::kNormal;
    r.ropeLoad = s.ropeLoad;
    r.ropeOverloadLimit = ropeLimit_;
    if (s.bitLoad <= 0.0) lastOffBottom_ = smp.t;
    r.alarms.strokeLimit = r.strokeBand == StrokeBand::kLimit;
    r.alarms.bitOffBottom = smp.t - lastOffBottom_ <= settings_.offBottomHold;
    r.alarms.ropeOverload = s.ropeLoad >= ropeLimit_;
    return r;
}

}  // namespace heavelab
