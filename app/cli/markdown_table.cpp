#include "markdown_table.h"

namespace heavelab::cli {
namespace {

std::string escapeCell(const std::string& text) {
    std::string out;
    for (char c : text) {
        if (c == '\n') {
            out += ' ';
            continue;
        }
        if (c == '|') out += '\\';
        out += c;
    }
    return out;
}

void printRow(std::ostream& out, const std::vector<std::string>& row) {
    out << '|';
    for (const std::string& cell : row) out << ' ' << escapeCell(cell) << " |";
    out << '\n';
}

}  // namespace

void MarkdownTable::print(std::ostream& out) const {
    printRow(out, header_);
    out << '|';
    for (std::size_t i = 0; i < header_.size(); ++i) out << "---|";
    out << '\n';
    for (const auto& row : rows_) printRow(out, row);
}

std::string markdownCode(std::string_view text) {
    std::string s = "`";  // appended, not operator+: GCC 12 warns falsely (-Wrestrict)
    s.append(text).append("`");
    return s;
}

}  // namespace heavelab::cli
