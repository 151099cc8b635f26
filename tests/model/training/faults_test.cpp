// Named faults: each produces one event that validateEvents accepts on the presets,
// with the documented arithmetic on the parameters in force, and a live (continued) edit.
#include <gtest/gtest.h>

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

TEST(Faults, ApplyingEachFaultLiveContinuesTheRun) {
    const Params p = presetById("A3").params;
    for (const FaultSpec& f : faultTable()) {
        SCOPED_TRACE(std::string(f.key));
        Simulation sim(p);
        struct : SampleSink {
            void onSample(const Sample&) override {}
        } d;
        sim.advanceTo(2.0, d);
        const ScenarioEvent e = makeFaultEvent(f.id, sim.params(), sim.time());
        EXPECT_EQ(sim.setParams(applyEvent(sim.params(), e)), EditEffect::kContinued);
        EXPECT_EQ(sim.time(), 2.0);
    }
}
