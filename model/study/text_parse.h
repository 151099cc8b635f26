// Small whole-text number parsers shared by the study files (std::from_chars: the whole text,
// no locale, no leading '+' or spaces), and the split on one separator.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace heavelab::study::detail {

std::optional<double> parseFiniteDouble(const std::string& text);  // finite numbers only
std::optional<long> parseWholeLong(const std::string& text);
std::vector<std::string> split(const std::string& text, char sep);
std::string trim(const std::string& text);  // spaces and tabs at both ends

}  // namespace heavelab::study::detail
