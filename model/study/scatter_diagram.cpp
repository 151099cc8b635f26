// Scatter diagram CSV reader and the Tz -> Tp conversion; format and formulas in
// scatter_diagram.h.
#include "model/study/scatter_diagram.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "model/physics/params.h"
#include "model/study/text_parse.h"

namespace heavelab::study {
namespace {

// Hostile-input bounds: a metocean table has tens of bins, not millions.
constexpr std::size_t kMaxBins = 1000;
constexpr std::size_t kMaxFileBytes = 16u << 20;

std::string stripCr(std::string line) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return line;
}

}  // namespace

bool ScatterDiagram::normalised() const { return std::abs(total - 1.0) > 1e-12; }

ScatterDiagram parseScatterDiagram(const std::string& text, const std::string& name) {
    ScatterDiagram d;
    d.name = name;
    std::istringstream in(text);
    std::string raw;
    std::size_t lineNo = 0;
    bool header = false;
    auto bad = [&](const std::string& why) {
        return std::invalid_argument(name + ": line " + std::to_string(lineNo) + ": " + why);
    };
    while (std::getline(in, raw)) {
        ++lineNo;
        const std::string line = detail::trim(stripCr(raw));
        if (line.empty() || line[0] == '#') continue;
        std::vector<std::string> cells = detail::split(line, ',');
        for (auto& c : cells) c = detail::trim(c);
        if (cells.size() < 2) throw bad("expected at least two comma-separated cells");
        if (cells.size() - 1 > kMaxBins)
            throw bad("more than " + std::to_string(kMaxBins) + " period bins");
        if (!header) {
            if (cells[0] == "Hs\\Tp") d.period = ScatterPeriod::kTp;
            else if (cells[0] == "Hs\\Tz") d.period = ScatterPeriod::kTz;
            else throw bad("the first cell is '" + cells[0] + "', expected 'Hs\\Tp' or 'Hs\\Tz'");
            for (std::size_t j = 1; j < cells.size(); ++j) {
                const auto v = detail::parseFiniteDouble(cells[j]);
                if (!v || *v <= 0)
                    throw bad(std::string(d.periodName()) + " bin centre '" + cells[j] +
                              "' is not a positive number of seconds");
                if (!d.periods.empty() && *v <= d.periods.back())
                    throw bad(std::string(d.periodName()) + " bin centres must increase ('" +
                              cells[j] + "' after " + cells[j - 1] + ")");
                d.periods.push_back(*v);
            }
            header = true;
            continue;
        }
        if (cells.size() != d.periods.size() + 1)
            throw bad("expected " + std::to_string(d.periods.size() + 1) + " cells (Hs and " +
                      std::to_string(d.periods.size()) + " occurrences), got " +
                      std::to_string(cells.size()));
        if (d.hs.size() >= kMaxBins) throw bad("more than " + std::to_string(kMaxBins) + " Hs rows");
        const auto hs = detail::parseFiniteDouble(cells[0]);
        if (!hs || *hs <= 0) throw bad("Hs bin centre '" + cells[0] + "' is not a positive number of metres");
        if (!d.hs.empty() && *hs <= d.hs.back())
            throw bad("Hs bin centres must increase ('" + cells[0] + "' after a row of Hs " +
                      formatValue(d.hs.back()) + ")");
        d.hs.push_back(*hs);
        for (std::size_t j = 1; j < cells.size(); ++j) {
            const auto v = detail::parseFiniteDouble(cells[j].empty() ? "0" : cells[j]);
            if (!v || *v < 0)
                throw bad("occurrence '" + cells[j] + "' (Hs " + cells[0] + " m, " +
                          d.periodName() + " " + formatValue(d.periods[j - 1]) +
                          " s) is not a number >= 0");
            d.occurrence.push_back(*v);
            d.total += *v;
        }
    }
    if (!header) throw std::invalid_argument(name + ": no header row 'Hs\\Tp,...' or 'Hs\\Tz,...'");
    if (d.hs.empty()) throw std::invalid_argument(name + ": no Hs rows after the header row");
    if (!(d.total > 0) || !std::isfinite(d.total))
        throw std::invalid_argument(name + ": the occurrences sum to " + formatValue(d.total) +
                                    "; at least one cell must be > 0");
    return d;
}

ScatterDiagram loadScatterDiagram(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument(path + ": cannot open the scatter diagram");
    std::string text;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxFileBytes)
            throw std::invalid_argument(path + ": larger than " +
                                        std::to_string(kMaxFileBytes >> 20) +
                                        " MB; not a scatter diagram");
    }
    if (in.bad()) throw std::invalid_argument(path + ": cannot read the scatter diagram");
    return parseScatterDiagram(text, path);
}

double tpFromTz(double tz, double gamma) {
    const double g = gamma;
    return tz / (0.6673 + 0.05037 * g - 0.006230 * g * g + 0.0003341 * g * g * g);
}

}  // namespace heavelab::study
