#include "text_table.h"

#include <algorithm>

namespace heavelab::cli {
namespace {

// Display width in code points, so "°" or "ζ" in a cell do not shift the columns.
std::size_t displayWidth(const std::string& s) {
    return static_cast<std::size_t>(
        std::count_if(s.begin(), s.end(), [](char c) { return (c & 0xC0) != 0x80; }));
}

}  // namespace

void TextTable::print(std::ostream& out) const {
    std::vector<std::size_t> width(header_.size(), 0);
    auto measure = [&](const std::vector<std::string>& row) {
        for (std::size_t i = 0; i < row.size() && i < width.size(); ++i)
            width[i] = std::max(width[i], displayWidth(row[i]));
    };
    measure(header_);
    for (const auto& r : rows_) measure(r);
    auto emit = [&](const std::vector<std::string>& row) {
        for (std::size_t i = 0; i < row.size(); ++i) {
            out << row[i];
            if (i + 1 < row.size()) out << std::string(width[i] - displayWidth(row[i]) + 2, ' ');
        }
        out << '\n';
    };
    emit(header_);
    for (const auto& r : rows_) emit(r);
}

}  // namespace heavelab::cli
