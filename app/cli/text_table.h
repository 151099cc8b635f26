// Plain-text tables for terminal output: left-aligned columns, two spaces apart.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace heavelab::cli {

class TextTable {
public:
    explicit TextTable(std::vector<std::string> header) : header_(std::move(header)) {}
    void addRow(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    // The last column is not padded, so long descriptions do not add trailing blanks.
    void print(std::ostream& out) const;
private:
    std::vector<std::string> header_;
    std::vector<std::vector<std::string>> rows_;
};

}  // namespace heavelab::cli
