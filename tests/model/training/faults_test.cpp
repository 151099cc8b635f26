// Named faults: each produces one event that validateEvents accepts on the presets, with the
// documented arithmetic on the parameters in force, and a live (continued) edit whose physical
// effect on the run is the fault's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "model/training/faults.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "model/training/wob_setpoint.h"

using namespace heavelab;

namespace {
double valueOf(const ScenarioEvent& e, P k) {
    for (const auto& [key, v] : e.set)
        if (key == k) return v;
    ADD_FAILURE() << "key " << paramSpec(k).key << " not set";
    return NAN;
}
}  // namespace

TEST(Faults, TableRowsHaveUniqueKeysAndNamesAnEffectAndAMaker) {
    const auto t = faultTable();
    ASSERT_FALSE(t.empty());
    EXPECT_EQ(t.front().id, FaultId::kActuatorFailure);
    std::set<std::string_view> keys, names;
    for (const FaultSpec& f : t) {
        keys.insert(f.key);
        names.insert(f.name);
        EXPECT_EQ(&faultSpec(f.id), &f);
        EXPECT_EQ(findFault(f.key), &f);
        EXPECT_EQ(findFault(f.name), &f);
        EXPECT_FALSE(f.description.empty());
        EXPECT_FALSE(f.effect.empty());
        EXPECT_NE(f.make, nullptr);
        EXPECT_TRUE(f.live);
        if (f.hasSize) {
            EXPECT_GE(f.defaultSize, f.minSize);
            EXPECT_LE(f.defaultSize, f.maxSize);
        }
    }
    EXPECT_EQ(keys.size(), t.size());
    EXPECT_EQ(names.size(), t.size());
    EXPECT_EQ(findFault("no such fault"), nullptr);
}

TEST(Faults, EveryFaultGivesAnEventValidateEventsAcceptsOnEveryPreset) {
    for (const Scenario& sc : presets()) {
        Params p = sc.params;
        for (const FaultSpec& f : faultTable()) {
            SCOPED_TRACE(sc.id + " / " + std::string(f.key));
            ScenarioEvent e;
            try {
                e = makeFaultEvent(f.id, p, 50.0);
            } catch (const std::invalid_argument& err) {
                // the only refusals: a zero base value the factor cannot raise (none today)
                ADD_FAILURE() << err.what();
                continue;
            }
            EXPECT_EQ(e.t, 50.0);
            EXPECT_EQ(e.label, std::string(f.name));
            EXPECT_EQ(e.by, EventSource::kInstructor);
            EXPECT_FALSE(e.set.empty());
            EXPECT_NO_THROW(validateEvents(p, {e}));
        }
    }
}

TEST(Faults, ArithmeticOnTheParametersInForce) {
    Params p = presetById("A3").params;
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kActuatorFailure, p, 1), P::active_on), 0.0);
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kSealWear, p, 1), P::F1), 2 * p[P::F1]);
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kSealWear, p, 1, 3.5), P::F1), 3.5 * p[P::F1]);
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kAirBankIsolation, p, 1), P::V0), 0.2 * p[P::V0]);
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kSensorGainError, p, 1), P::sensor_gain), 0.8);
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kSensorBias, p, 1, -0.01), P::sensor_bias), -0.01);
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kSensorDropout, p, 1), P::sensor_hold), 1.0);
    EXPECT_DOUBLE_EQ(valueOf(makeFaultEvent(FaultId::kTransportDelay, p, 1), P::tau_d),
                     p[P::tau_d] + 0.05);
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kSeaStateRising, p, 1), P::heave_amp),
              2 * p[P::heave_amp]);
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kHardStringer, p, 1, 2), P::k6), 2 * p[P::k6]);
    // delay switched off: the fault switches it on at the size
    Params noDelay = p;
    noDelay.set(P::tau_d, 0.0);
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kTransportDelay, noDelay, 1, 0.03), P::tau_d), 0.03);
    // JONSWAP: Hs scales
    Params j = presetById("J1").params;
    EXPECT_EQ(valueOf(makeFaultEvent(FaultId::kSeaStateRising, j, 1, 1.5), P::Hs), 1.5 * j[P::Hs]);
    // WOB setpoint: +20 kN of static bit load
    const ScenarioEvent w = makeFaultEvent(FaultId::kWobSetpoint, p, 1);
    const Params after = applyEvent(p, w);
    EXPECT_NEAR(wobSetpoint(after, buildModelConstants(after)), p[P::W_bit] + 20000, 1e-6);
}

TEST(Faults, SizesOutsideTheRangeAreRefusedNamingTheFault) {
    const Params p = presetById("A3").params;
    try {
        (void)makeFaultEvent(FaultId::kSealWear, p, 1, 50);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("seal wear"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("[1, 10]"), std::string::npos) << e.what();
    }
    // within the fault's range but past the parameter's: F1 max is 2e5 N
    Params big = p;
    big.set(P::F1, 150000);
    try {
        (void)makeFaultEvent(FaultId::kSealWear, big, 1, 2);
        FAIL();
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("F1"), std::string::npos) << e.what();
    }
}

namespace {
// Mean and peak-to-peak of the signals a fault acts on, over the samples from t0 on.
struct Window : SampleSink {
    explicit Window(double from) : t0(from) {}
    struct Range {
        double sum = 0, lo = INFINITY, hi = -INFINITY;
        void add(double v) {
            sum += v;
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        double pp() const { return hi - lo; }
    };
    double t0;
    long n = 0;
    Range bit, air, heave, comp, act;
    void onSample(const Sample& smp) override {
        if (smp.t < t0) return;
        ++n;
        bit.add(smp.s.bitLoad);
        air.add(smp.s.airPressure);
        heave.add(smp.s.heave);
        comp.add(smp.s.comp);
        act.add(smp.s.actForce);
    }
    double mean(const Range& r) const { return r.sum / static_cast<double>(n); }
};

// A3 to 20 s, the fault (if any) applied there, then the window [40, 60] s after it settled.
Window runA3(const FaultSpec* fault) {
    Simulation sim(presetById("A3").params);
    struct : SampleSink {
        void onSample(const Sample&) override {}
    } drop;
    sim.advanceTo(20.0, drop);
    if (fault) {
        const ScenarioEvent e = makeFaultEvent(fault->id, sim.params(), sim.time());
        EXPECT_EQ(sim.setParams(applyEvent(sim.params(), e)), EditEffect::kContinued);
        EXPECT_EQ(sim.time(), 20.0);
    }
    Window w(40.0);
    sim.advanceTo(60.0, w);
    return w;
}
}  // namespace

// Each fault, triggered mid-run on A3 (active compensation, regular sea: bit-load variation
// 6.6 kN peak to peak), continues the run and changes it the way the fault means, by a margin
// far beyond solver noise.
TEST(Faults, EachFaultAppliedLiveContinuesTheRunAndHasItsPhysicalEffect) {
    const Window base = runA3(nullptr);
    ASSERT_GT(base.n, 0);
    for (const FaultSpec& f : faultTable()) {
        SCOPED_TRACE(std::string(f.key));
        const Window w = runA3(&f);
        ASSERT_EQ(w.n, base.n);
        switch (f.id) {
        case FaultId::kActuatorFailure:  // no actuator force; the string follows the sea again
            EXPECT_EQ(w.act.lo, 0.0);
            EXPECT_EQ(w.act.hi, 0.0);
            EXPECT_GT(w.bit.pp(), 10 * base.bit.pp());
            break;
        case FaultId::kSealWear:  // twice the seal friction: more actuator force, rougher bit
            EXPECT_GT(w.act.pp(), 1.2 * base.act.pp());
            EXPECT_GT(w.bit.pp(), 1.5 * base.bit.pp());
            break;
        case FaultId::kAirBankIsolation:  // a fifth of the gas volume: a stiffer spring
            EXPECT_GT(w.air.pp(), 3 * base.air.pp());
            break;
        case FaultId::kSensorGainError:  // 80 % of the heave measured: a fifth left uncompensated
            EXPECT_GT(w.bit.pp(), 10 * base.bit.pp());
            break;
        case FaultId::kSensorBias:  // a rate bias integrates into an offset of the compensator
            EXPECT_LT(w.mean(w.comp), base.mean(base.comp) - 0.05);
            EXPECT_GT(w.mean(w.bit), base.mean(base.bit) + 30000);
            break;
        case FaultId::kSensorDropout:  // the held measurement: the compensator stops following
            EXPECT_GT(w.comp.pp(), 50 * base.comp.pp());
            EXPECT_GT(w.bit.pp(), 30 * base.bit.pp());
            break;
        case FaultId::kTransportDelay:  // compensation 50 ms late
            EXPECT_GT(w.bit.pp(), 2 * base.bit.pp());
            break;
        case FaultId::kSeaStateRising:  // twice the heave amplitude, exactly
            EXPECT_NEAR(w.heave.pp(), 2 * base.heave.pp(), 1e-9);
            break;
        case FaultId::kHardStringer:  // a stiffer formation: more bit-load variation
            EXPECT_GT(w.bit.pp(), 1.3 * base.bit.pp());
            break;
        case FaultId::kWobSetpoint:  // +20 kN of static bit load
            EXPECT_NEAR(w.mean(w.bit) - base.mean(base.bit), 20000, 200);
            break;
        }
    }
}

TEST(Faults, ARepairSetsTheFaultsKeysBackToTheStartValuesAndOnlyPhysicalOnesHaveOne) {
    const std::set<FaultId> repairable = {FaultId::kActuatorFailure, FaultId::kAirBankIsolation,
                                          FaultId::kSensorGainError, FaultId::kSensorBias,
                                          FaultId::kSensorDropout};
    for (const Scenario& sc : presets()) {
        const Params& start = sc.params;
        for (const FaultSpec& f : faultTable()) {
            SCOPED_TRACE(sc.id + " / " + std::string(f.key));
            EXPECT_EQ(!f.repair.empty(), repairable.count(f.id) == 1);
            const ScenarioEvent fault = makeFaultEvent(f.id, start, 40.0);
            const Params broken = applyEvent(start, fault);
            if (f.repair.empty()) {
                EXPECT_THROW(makeRepairEvent(f.id, broken, start, 60.0), std::invalid_argument);
                continue;
            }
            const ScenarioEvent repair = makeRepairEvent(f.id, broken, start, 60.0);
            EXPECT_EQ(repair.t, 60.0);
            EXPECT_EQ(repair.label, "repair: " + std::string(f.name));
            EXPECT_EQ(repair.by, EventSource::kInstructor);
            ASSERT_EQ(repair.set.size(), fault.set.size());
            const Params fixed = applyEvent(broken, repair);
            for (const auto& [key, v] : fault.set) EXPECT_EQ(fixed[key], start[key]) << paramSpec(key).key;
            EXPECT_NO_THROW(validateEvents(start, {fault, repair}));
        }
    }
    // by hand: the dropout's repair reconnects the sensor, the air bank's restores V0
    const Params a3 = presetById("A3").params;
    const Params held = applyEvent(a3, makeFaultEvent(FaultId::kSensorDropout, a3, 1.0));
    EXPECT_EQ(held[P::sensor_hold], 1.0);
    EXPECT_EQ(valueOf(makeRepairEvent(FaultId::kSensorDropout, held, a3, 2.0), P::sensor_hold), 0.0);
    const Params closed = applyEvent(a3, makeFaultEvent(FaultId::kAirBankIsolation, a3, 1.0));
    EXPECT_DOUBLE_EQ(closed[P::V0], 0.2 * a3[P::V0]);
    EXPECT_EQ(valueOf(makeRepairEvent(FaultId::kAirBankIsolation, closed, a3, 2.0), P::V0), a3[P::V0]);
}
