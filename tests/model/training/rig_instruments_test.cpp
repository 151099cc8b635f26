// The driller's instruments against closed forms: the display filter's step response, the
// off-bottom zero (the buoyant string weight of the static balance), the WOB indicator = W at equilibrium (with and
// without the impedance sub), the slack-off setpoint, stroke bands and alarms.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "model/physics/model_setup.h"
#include "model/training/rig_instruments.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "model/training/wob_setpoint.h"

using namespace heavelab;

namespace {

struct Collect : SampleSink {
    std::vector<Sample> samples;
    void onSample(const Sample& s) override { samples.push_back(s); }
};

Sample at(double t) {
    Sample s;
    s.t = t;
    return s;
}

Params still(const char* preset) {
    Params p = presetById(preset).params;
    p.set(P::heave_amp, 0.0);  // vessel still: the run stays at the balanced equilibrium
    return p;
}

}  // namespace

TEST(RigInstruments, DisplayFilterStepResponseIsTheFirstOrderClosedForm) {
    const Params p = presetById("A3").params;
    const ModelConstants c = buildModelConstants(p);
    InstrumentSettings set;
    set.filterTau = 0.8;
    RigInstruments inst(p, c, set);
    const double dt = 0.005, h1 = 800e3, h2 = 850e3;
    const int j = 100;
    for (int k = 0; k < 1000; ++k) {
        Sample s = at(k * dt);
        s.s.hookLoad = k < j ? h1 : h2;
        const InstrumentReading r = inst.update(s);
        // the input held over (t_{k-1}, t_k]: y_k = h2 - (h2 - h1) exp(-(k - j + 1) dt / tau)
        const double expected = k < j ? h1 : h2 - (h2 - h1) * std::exp(-(k - j + 1) * dt / 0.8);
        ASSERT_NEAR(r.hookLoad, expected, 1e-6) << "k = " << k;
        EXPECT_EQ(r.hookLoadRaw, s.s.hookLoad);
        EXPECT_DOUBLE_EQ(r.wobIndicator, r.hookLoadZero - r.hookLoad);
    }
    // after one time constant 63.2 % of the step
    inst.reset();
    Sample s0 = at(0);
    s0.s.hookLoad = 0;
    inst.update(s0);
    Sample s1 = at(0.8);
    s1.s.hookLoad = 1.0;
    EXPECT_NEAR(inst.update(s1).hookLoad, 1.0 - std::exp(-1.0), 1e-15);
}

TEST(RigInstruments, ZeroOffBottomIsTheBuoyantStringWeight) {
    for (const char* id : {"A3", "A4", "I1", "I2"}) {
        SCOPED_TRACE(id);
        const Params p = presetById(id).params;
        const ModelConstants c = buildModelConstants(p);
        const double mbs = p.flag(P::sub_on) ? p[P::m_bs] : 0.0;
        const double zero = p[P::B] * (c.depth.m3 + c.depth.m4 + mbs) * p[P::g];
        RigInstruments t3(p, c);
        const InstrumentReading r = t3.update(at(0));
        EXPECT_NEAR(r.hookLoadZero, zero, 1e-6);
        InstrumentSettings rope;
        rope.source = HookLoadSource::kRopeLoadT2;
        RigInstruments t2(p, c, rope);
        EXPECT_NEAR(t2.update(at(0)).hookLoadZero, zero + p[P::m2] * p[P::g], 1e-6);
    }
    // static balance of A1: T3 = 861.468 kN with W = 60 kN on bottom, so 921.468 kN hung off bottom
    const Params a1 = presetById("A1").params;
    RigInstruments i(a1, buildModelConstants(a1));
    EXPECT_NEAR(i.update(at(0)).hookLoadZero, 921.468e3, 1.0);
}

TEST(RigInstruments, StaticWobIndicatorEqualsWWithAndWithoutTheSub) {
    for (const char* id : {"A3", "I1"}) {
        SCOPED_TRACE(id);
        const Params p = still(id);
        Simulation sim(p);
        Collect col;
        sim.advanceTo(2.0, col);
        for (HookLoadSource src : {HookLoadSource::kHookLoadT3, HookLoadSource::kRopeLoadT2}) {
            InstrumentSettings set;
            set.source = src;
            RigInstruments inst(p, sim.constants(), set);
            InstrumentReading r;
            for (const Sample& s : col.samples) r = inst.update(s);
            EXPECT_NEAR(r.wobIndicator, p[P::W_bit], 1e-3);  // N
            EXPECT_NEAR(r.bitLoad, p[P::W_bit], 1e-3);
            // downhole string load sensor: F_sub + B m_bs g with the sub (F_sub0 = W - B m_bs g)
            EXPECT_NEAR(r.stringLoadWob, p[P::W_bit], 1e-3);
            EXPECT_NEAR(r.wobSetpoint, p[P::W_bit], 1e-9);
            EXPECT_FALSE(r.alarms.any());
        }
    }
}

TEST(RigInstruments, WithTheSubTheZeroCarriesTheSubWeightAndOnlyAStringLoadSensorShowsTheWob) {
    // Same formation and bit weight, sub on and off: the off-bottom zero differs by the buoyant
    // weight of the sub and bit, B m_bs g. On a heaving rig (I1) the sub isolates the bit: the
    // true bit load hardly moves, but the hook load still swings, and so does the hook-load WOB
    // indicator even after its filter (the paper's point: hook-load swings are not the WOB).
    // A string load sensor (through the sub) follows the true bit load.
    const Params i1 = presetById("I1").params;
    Params a = i1;
    a.set(P::sub_on, 0.0);
    const ModelConstants ci = buildModelConstants(i1), ca = buildModelConstants(a);
    RigInstruments withSub(i1, ci), without(a, ca);
    EXPECT_NEAR(withSub.update(at(0)).hookLoadZero - without.update(at(0)).hookLoadZero,
                i1[P::B] * i1[P::m_bs] * i1[P::g], 1e-6);
    // I1 heaving: indicator swing vs. bit-load swing over [100, 120) s
    Simulation sim(i1);
    Collect col;
    sim.advanceTo(120.0, col);
    RigInstruments inst(i1, ci);
    double indMin = 1e300, indMax = -1e300, bitMin = 1e300, bitMax = -1e300, dMax = 0;
    for (const Sample& s : col.samples) {
        const InstrumentReading r = inst.update(s);
        if (s.t < 100.0) continue;
        indMin = std::min(indMin, r.wobIndicator);
        indMax = std::max(indMax, r.wobIndicator);
        bitMin = std::min(bitMin, r.bitLoad);
        bitMax = std::max(bitMax, r.bitLoad);
        dMax = std::max(dMax, std::abs(r.stringLoadWob - r.bitLoad));
    }
    // both centre on W; the indicator swings several times more than the bit load
    // (measured: 1.27 kN against 0.24 kN p-p)
    EXPECT_NEAR(0.5 * (indMin + indMax), i1[P::W_bit], 5e3);
    EXPECT_NEAR(0.5 * (bitMin + bitMax), i1[P::W_bit], 1e3);
    EXPECT_GT(indMax - indMin, 3.0 * (bitMax - bitMin));
    // the string load sensor differs from F_c only by the sub-and-bit inertia m_bs a_b
    EXPECT_LT(dMax, 0.25 * (bitMax - bitMin) + 100.0);
}

TEST(RigInstruments, SlackOffMovesTheStaticBitLoadByTheSetpointChange) {
    // active, vessel still: y_ref_offset = trimForWob(W + 20 kN); the bit load settles at the new
    // setpoint (x5 stays 0 without heave, so the actuator holds the rod: k_h + k_air in series
    // with rope, string and rock)
    const Params p = still("A3");
    const ModelConstants c = buildModelConstants(p);
    const double target = p[P::W_bit] + 20000.0;
    const double trim = trimForWob(p, c, target);
    // the exact static balance departs from the linearised one by the air spring's curvature
    EXPECT_NEAR(trim, 20000.0 / staticBitStiffness(c), 1e-6 * trim);
    Simulation sim(p);
    sim.setEventSchedule(EventSchedule({{1.0, {{P::y_ref_offset, trim}}, "slack off"}}));
    Collect col;
    sim.advanceTo(40.0, col);
    double mean = 0;
    int n = 0;
    for (const Sample& s : col.samples)
        if (s.t >= 30.0) {
            mean += s.s.bitLoad;
            ++n;
        }
    mean /= n;
    EXPECT_NEAR(mean, target, 0.01 * 20000.0) << "k_static = " << staticBitStiffness(c);
    RigInstruments inst(applyEvent(p, {1.0, {{P::y_ref_offset, trim}}, ""}), sim.constants());
    EXPECT_NEAR(inst.update(col.samples.back()).wobSetpoint, target, 1e-6);
}

TEST(RigInstruments, StrokeBandsAndAlarmsAtTheirThresholds) {
    const Params p = presetById("A3").params;
    const ModelConstants c = buildModelConstants(p);
    RigInstruments inst(p, c);
    const double half = 0.5 * p[P::stroke_max];
    Sample s = at(0);
    s.s.bitLoad = 60e3;
    s.s.ropeLoad = c.bal.T2;
    s.s.stroke = 0.69 * half;
    InstrumentReading r = inst.update(s);
    EXPECT_EQ(r.strokeBand, StrokeBand::kNormal);
    EXPECT_NEAR(r.strokeWarn, 0.7 * half, 1e-12);
    EXPECT_NEAR(r.strokeLimit, 0.9 * half, 1e-12);
    s.t = 0.1;
    s.s.stroke = -0.75 * half;
    EXPECT_EQ(inst.update(s).strokeBand, StrokeBand::kWarning);
    s.t = 0.2;
    s.s.stroke = 0.95 * half;
    r = inst.update(s);
    EXPECT_EQ(r.strokeBand, StrokeBand::kLimit);
    EXPECT_TRUE(r.alarms.strokeLimit);
    s.s.stroke = 0;
    // off bottom at 0.3 s, back on at 0.4 s: the alarm holds for 1 s after the last off sample
    s.t = 0.3;
    s.s.bitLoad = 0;
    EXPECT_TRUE(inst.update(s).alarms.bitOffBottom);
    s.s.bitLoad = 50e3;
    s.t = 1.3;
    EXPECT_TRUE(inst.update(s).alarms.bitOffBottom);
    s.t = 1.31;
    EXPECT_FALSE(inst.update(s).alarms.bitOffBottom);
    // rope overload at 1.1 x the static rope load
    s.s.ropeLoad = 1.099 * c.bal.T2;
    EXPECT_FALSE(inst.update(s).alarms.ropeOverload);
    s.s.ropeLoad = 1.1 * c.bal.T2;
    EXPECT_TRUE(inst.update(s).alarms.ropeOverload);
    EXPECT_THROW(RigInstruments(p, c, InstrumentSettings{0.0}), std::invalid_argument);
}
