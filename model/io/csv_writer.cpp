// CSV trajectory writer; format in csv_writer.h. Forces in kN, pressure in MPa, positions in m.
#include "model/io/csv_writer.h"

#include <charconv>

namespace heavelab {
namespace {

void put(std::ostream& out, double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.write(buf, r.ptr - buf);
}

}  // namespace

const std::vector<std::string>& csvColumns() {
    static const std::vector<std::string> cols{
        "t [s]",          "heave_x1 [m]",      "comp_x7 [m]",      "block_x9 [m]",
        "upper_x11 [m]",  "lower_x13 [m]",     "bit_pos [m]",      "stroke [m]",
        "bit_load [kN]",  "rope_load [kN]",    "act_force [kN]",   "hook_load_T3 [kN]",
        "lower_T4 [kN]",  "air_pressure [MPa]", "sub_z [m]",       "sub_force [kN]"};
    return cols;
}

void writeCsvHeader(std::ostream& out) {
    const auto& cols = csvColumns();
    for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
    out << '\n';
}

void writeCsvRow(std::ostream& out, const Sample& smp) {
    const Signals& s = smp.s;
    const double kN = 1e-3;
    const double vals[] = {smp.t,           s.heave,           s.comp,           s.block,
                           s.upper,         s.lower,           s.bitPos,         s.stroke,
                           s.bitLoad * kN,  s.ropeLoad * kN,   s.actForce * kN,  s.hookLoad * kN,
                           s.lowerTension * kN, s.airPressure * 1e-6, s.subZ,    s.subForce * kN};
    for (std::size_t i = 0; i < std::size(vals); ++i) {
        if (i) out.put(',');
        put(out, vals[i]);
    }
    out.put('\n');
}

CsvSink::CsvSink(std::ostream& out, bool header) : out_(out) {
    if (header) writeCsvHeader(out_);
}

void CsvSink::onSample(const Sample& sample) { writeCsvRow(out_, sample); }

}  // namespace heavelab
