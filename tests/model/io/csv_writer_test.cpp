// The trajectory CSV: its header and a row, byte for byte, from a sample with known signals.
#include <gtest/gtest.h>

#include <limits>
#include <sstream>
#include <string>

#include "model/io/csv_writer.h"

using namespace heavelab;

namespace {

Sample knownSample() {
    Sample smp;
    smp.t = 1.25;
    Signals& s = smp.s;
    s.heave = 0.5;
    s.comp = -0.25;
    s.block = -0.375;
    s.upper = -1.5;
    s.lower = -2.75;
    s.bitPos = -3.125;
    s.stroke = -0.75;
    s.bitLoad = 60000;
    s.ropeLoad = 1250000;
    s.actForce = -2500;
    s.hookLoad = 1000000;
    s.lowerTension = 250000;
    s.airPressure = 12500000;
    s.subZ = 1.0625;
    s.subForce = 61000;
    // not in the CSV
    s.bitVel = 9;
    s.airForce = 9;
    smp.x[kX5ActPos] = 9;
    return smp;
}

}  // namespace

TEST(CsvWriter, HeaderNamesTheColumnsWithTheirUnitsInFileOrder) {
    std::ostringstream out;
    writeCsvHeader(out);
    EXPECT_EQ(out.str(),
              "t [s],heave_x1 [m],comp_x7 [m],block_x9 [m],upper_x11 [m],lower_x13 [m],"
              "bit_pos [m],stroke [m],bit_load [kN],rope_load [kN],act_force [kN],"
              "hook_load_T3 [kN],lower_T4 [kN],air_pressure [MPa],sub_z [m],sub_force [kN]\n");
    EXPECT_EQ(csvColumns().size(), 16u);
}

TEST(CsvWriter, RowWritesForcesInKilonewtonsAndPressureInMegapascals) {
    std::ostringstream out;
    writeCsvRow(out, knownSample());
    EXPECT_EQ(out.str(),
              "1.25,0.5,-0.25,-0.375,-1.5,-2.75,-3.125,-0.75,60,1250,-2.5,1000,250,12.5,1.0625,61\n");
}

TEST(CsvWriter, SinkWritesTheHeaderOnceThenOneRowPerSample) {
    std::ostringstream out;
    CsvSink sink(out);
    sink.onSample(knownSample());
    sink.onSample(knownSample());
    std::ostringstream want;
    writeCsvHeader(want);
    writeCsvRow(want, knownSample());
    writeCsvRow(want, knownSample());
    EXPECT_EQ(out.str(), want.str());
}
