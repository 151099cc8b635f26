// Numeric CSV tables (numeric_csv.h): header, '#' comments, numbers parsed with from_chars (the
// C locale's decimal point whatever the user's locale).
#include "model/physics/numeric_csv.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "model/util/text_limits.h"

namespace heavelab {
namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
    return s;
}

std::vector<std::string_view> splitCells(std::string_view line) {
    std::vector<std::string_view> cells;
    std::size_t start = 0;
    for (;;) {
        const std::size_t comma = line.find(',', start);
        cells.push_back(trim(line.substr(start, comma - start)));
        if (comma == std::string_view::npos) return cells;
        start = comma + 1;
    }
}

[[noreturn]] void failAt(const std::string& source, int line, const std::string& what) {
    throw std::invalid_argument(shortenForMessage(source) + ": line " + std::to_string(line) +
                                ": " + what);
}

}  // namespace

NumericCsv parseNumericCsv(std::string_view text, const std::string& source) {
    NumericCsv csv;
    int lineNo = 0;
    std::size_t pos = 0;
    while (pos < text.size()) {
        const std::size_t nl = text.find('\n', pos);
        const std::string_view raw = text.substr(pos, nl - pos);
        pos = nl == std::string_view::npos ? text.size() : nl + 1;
        ++lineNo;
        const std::string_view line = trim(raw);
        if (line.empty() || line.front() == '#') continue;
        const auto cells = splitCells(line);
        if (csv.header.empty()) {
            for (auto c : cells) csv.header.emplace_back(c);
            continue;
        }
        if (cells.size() != csv.header.size())
            failAt(source, lineNo, std::to_string(cells.size()) + " cells, the header has " +
                                       std::to_string(csv.header.size()));
        std::vector<double> row;
        row.reserve(cells.size());
        for (std::size_t c = 0; c < cells.size(); ++c) {
            double v = 0;
            const char* b = cells[c].data();
            const char* e = b + cells[c].size();
            const auto r = std::from_chars(b, e, v);
            if (cells[c].empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
                failAt(source, lineNo, csv.header[c] + " = '" +
                                           shortenForMessage(cells[c], kMessageFieldChars) +
                                           "' is not a finite number");
            row.push_back(v);
        }
        csv.rows.push_back(std::move(row));
        csv.lines.push_back(lineNo);
    }
    if (csv.header.empty())
        throw std::invalid_argument(shortenForMessage(source) + ": no header line");
    return csv;
}

std::string readBoundedFile(const std::filesystem::path& path, std::size_t maxBytes,
                            std::string_view what) {
    const std::string name = shortenForMessage(path.string());
    if (path.empty()) throw std::invalid_argument(std::string(what) + ": empty file name");
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec))
        throw std::invalid_argument(name + ": is a directory, not a " + std::string(what));
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::invalid_argument(name + ": cannot open the " + std::string(what));
    // in chunks: a limit of hundreds of MiB must not be allocated for a file of a few kB
    std::string text;
    std::string chunk(64 * 1024, '\0');
    while (text.size() <= maxBytes && in) {
        in.read(chunk.data(), static_cast<std::streamsize>(chunk.size()));
        text.append(chunk.data(), static_cast<std::size_t>(in.gcount()));
    }
    if (text.size() > maxBytes)
        throw std::invalid_argument(name + ": larger than " +
                                    std::to_string(maxBytes / (1024 * 1024)) + " MiB, not a " +
                                    std::string(what));
    if (in.bad()) throw std::invalid_argument(name + ": read error");
    return text;
}

}  // namespace heavelab
