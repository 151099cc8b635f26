// Numeric CSV tables for the heave input's files (vessel RAO tables, measured heave): a header
// line naming the columns, then rows of numbers; lines starting with '#' and blank lines are
// skipped. Every refusal is one line naming the file and the line number.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace heavelab {

struct NumericCsv {
    std::vector<std::string> header;       // column names as written, spaces trimmed
    std::vector<std::vector<double>> rows;  // each row has header.size() finite numbers
    std::vector<int> lines;                 // the file's line number (1-based) of each row
};

// Throws std::invalid_argument "<source>: line N: ..." for a row with the wrong number of cells,
// a cell that is not a finite number, or a file without a header.
NumericCsv parseNumericCsv(std::string_view text, const std::string& source);
// The text of a file of at most maxBytes bytes (a directory, /dev/zero or a huge file is refused
// with a one-line message naming `what`). Throws std::invalid_argument.
std::string readBoundedFile(const std::filesystem::path& path, std::size_t maxBytes,
                            std::string_view what);

}  // namespace heavelab
