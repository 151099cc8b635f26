// The signal table: one row per Sig with a unique key, CSV columns 0..n-1 without gaps, units
// consistent with the quantity, and each read function returning its own field of the sample.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "model/physics/signal_table.h"

using namespace heavelab;

TEST(SignalTable, OneRowPerSignalWithUniqueKeys) {
    const auto t = signalTable();
    ASSERT_EQ(t.size(), kSignalCount);
    std::set<std::string_view> keys;
    for (std::size_t i = 0; i < t.size(); ++i) {
        EXPECT_EQ(static_cast<std::size_t>(t[i].id), i);
        EXPECT_EQ(&signalSpec(t[i].id), &t[i]);
        EXPECT_EQ(findSignal(t[i].key), &t[i]);
        EXPECT_FALSE(t[i].label.empty());
        keys.insert(t[i].key);
    }
    EXPECT_EQ(keys.size(), t.size());
    EXPECT_EQ(findSignal("no_such_signal"), nullptr);
}

TEST(SignalTable, CsvColumnsAreContiguousAndLinearOutputsDistinct) {
    std::set<int> csv, linear;
    for (const SignalSpec& s : signalTable()) {
        if (s.csvColumn >= 0) {
            EXPECT_TRUE(csv.insert(s.csvColumn).second) << s.key;
        }
        if (s.linearOutput >= 0) {
            EXPECT_TRUE(linear.insert(s.linearOutput).second) << s.key;
        }
        EXPECT_EQ(s.linearise != nullptr, s.linearOutput >= 0) << s.key;
    }
    ASSERT_FALSE(csv.empty());
    EXPECT_EQ(*csv.begin(), 0);
    EXPECT_EQ(*csv.rbegin(), static_cast<int>(csv.size()) - 1);
}

TEST(SignalTable, SiUnitMatchesTheQuantityAndTheCsvUnitItsFactor) {
    for (const SignalSpec& s : signalTable()) {
        switch (s.quantity) {
            case SignalQuantity::kLength: EXPECT_EQ(s.unit, "m") << s.key; break;
            case SignalQuantity::kVelocity: EXPECT_EQ(s.unit, "m/s") << s.key; break;
            case SignalQuantity::kForce: EXPECT_EQ(s.unit, "N") << s.key; break;
            case SignalQuantity::kPressure: EXPECT_EQ(s.unit, "Pa") << s.key; break;
        }
    }
    EXPECT_EQ(csvUnit(SignalQuantity::kForce).unit, "kN");
    EXPECT_EQ(csvUnit(SignalQuantity::kForce).factor, 1e-3);
    EXPECT_EQ(csvUnit(SignalQuantity::kPressure).unit, "MPa");
    EXPECT_EQ(csvUnit(SignalQuantity::kPressure).factor, 1e-6);
    EXPECT_EQ(csvUnit(SignalQuantity::kLength).factor, 1.0);
}

TEST(SignalTable, EachRowReadsItsOwnValue) {
    // every signal set to a distinct value: a row reading another field shows up
    Sample smp;
    double v = 1.0;
    for (double* f : {&smp.s.heave, &smp.s.comp, &smp.s.block, &smp.s.upper, &smp.s.lower,
                      &smp.s.bitPos, &smp.s.bitVel, &smp.s.stroke, &smp.s.bitLoad,
                      &smp.s.ropeLoad, &smp.s.actForce, &smp.s.hookLoad, &smp.s.lowerTension,
                      &smp.s.subZ, &smp.s.subForce, &smp.s.airForce, &smp.s.airPressure})
        *f = v++;
    smp.x[kX5ActPos] = 100.0;
    EXPECT_EQ(signalSpec(Sig::heave).read(smp), 1.0);
    EXPECT_EQ(signalSpec(Sig::act_ext).read(smp), 100.0);
    EXPECT_EQ(signalSpec(Sig::comp).read(smp), 2.0);
    EXPECT_EQ(signalSpec(Sig::block).read(smp), 3.0);
    EXPECT_EQ(signalSpec(Sig::upper).read(smp), 4.0);
    EXPECT_EQ(signalSpec(Sig::lower).read(smp), 5.0);
    EXPECT_EQ(signalSpec(Sig::bit_pos).read(smp), 6.0);
    EXPECT_EQ(signalSpec(Sig::bit_vel).read(smp), 7.0);
    EXPECT_EQ(signalSpec(Sig::stroke).read(smp), 8.0);
    EXPECT_EQ(signalSpec(Sig::bit_load).read(smp), 9.0);
    EXPECT_EQ(signalSpec(Sig::rope_load).read(smp), 10.0);
    EXPECT_EQ(signalSpec(Sig::act_force).read(smp), 11.0);
    EXPECT_EQ(signalSpec(Sig::hook_load).read(smp), 12.0);
    EXPECT_EQ(signalSpec(Sig::lower_tension).read(smp), 13.0);
    EXPECT_EQ(signalSpec(Sig::sub_z).read(smp), 14.0);
    EXPECT_EQ(signalSpec(Sig::sub_force).read(smp), 15.0);
    EXPECT_EQ(signalSpec(Sig::air_force).read(smp), 16.0);
    EXPECT_EQ(signalSpec(Sig::air_pressure).read(smp), 17.0);
}
