// Markdown tables for the generated documentation (`params`, `presets`, `signals`, `faults`
// with --markdown): a header row, the |---| rule and one line per row. Cells are escaped so a
// '|' stays text and a line break does not end the row.
#pragma once

#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace heavelab::cli {

class MarkdownTable {
public:
    explicit MarkdownTable(std::vector<std::string> header) : header_(std::move(header)) {}
    void addRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    void print(std::ostream& out) const;
private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

// A code span: units and keys would otherwise turn "N*s/m" into emphasis.
std::string markdownCode(std::string_view text);

}  // namespace heavelab::cli
