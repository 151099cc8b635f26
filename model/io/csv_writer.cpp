// CSV trajectory writer; format in csv_writer.h. The columns are the signal table's rows with a
// CSV column, sorted by it; each value is the SI value times its quantity's CSV factor.
#include "model/io/csv_writer.h"

#include <algorithm>
#include <charconv>

#include "model/physics/signal_table.h"

namespace heavelab {
namespace {

void put(std::ostream& out, double v) {
    char buf[32];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.write(buf, r.ptr - buf);
}

struct CsvColumn {
    const SignalSpec* spec;
    double factor;
};

const std::vector<CsvColumn>& signalColumns() {
    static const std::vector<CsvColumn> cols = [] {
        std::vector<CsvColumn> v;
        for (const SignalSpec& s : signalTable())
            if (s.csvColumn >= 0) v.push_back({&s, csvUnit(s.quantity).factor});
        std::sort(v.begin(), v.end(), [](const CsvColumn& a, const CsvColumn& b) {
            return a.spec->csvColumn < b.spec->csvColumn;
        });
        return v;
    }();
    return cols;
}

}  // namespace

const std::vector<std::string>& csvColumns() {
    static const std::vector<std::string> names = [] {
        std::vector<std::string> v{"t [s]"};
        for (const CsvColumn& c : signalColumns())
            v.push_back(std::string(c.spec->csvName) + " [" +
                        std::string(csvUnit(c.spec->quantity).unit) + "]");
        return v;
    }();
    return names;
}

void writeCsvHeader(std::ostream& out) {
    const auto& cols = csvColumns();
    for (std::size_t i = 0; i < cols.size(); ++i) out << (i ? "," : "") << cols[i];
    out << '\n';
}

void writeCsvRow(std::ostream& out, const Sample& smp) {
    put(out, smp.t);
    for (const CsvColumn& c : signalColumns()) {
        out.put(',');
        put(out, c.spec->read(smp) * c.factor);
    }
    out.put('\n');
}

CsvSink::CsvSink(std::ostream& out, bool header) : out_(out) {
    if (header) writeCsvHeader(out_);
}

void CsvSink::onSample(const Sample& sample) { writeCsvRow(out_, sample); }

}  // namespace heavelab
