// CSV trajectory output: one row per output sample, the time and then the output signals that
// have a CSV column in the signal table (model/physics/signal_table.h), in that column order.
// Header carries units ("t [s]", "bit_load [kN]", ...; csvUnit()). Numbers are written with the
// shortest round-trip representation, so a CSV is bit-for-bit reproducible and lossless.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "model/physics/signals.h"

namespace heavelab {

// Column names with units, in output order.
const std::vector<std::string>& csvColumns();
void writeCsvHeader(std::ostream& out);
void writeCsvRow(std::ostream& out, const Sample& s);

class CsvSink : public SampleSink {
public:
    explicit CsvSink(std::ostream& out, bool header = true);
    void onSample(const Sample& sample) override;
private:
    std::ostream& out_;
};

}  // namespace heavelab
