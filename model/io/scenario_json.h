// Checked JSON reading for scenario files: nlohmann-json with the hostile-input bounds of
// scenario.h (nesting depth, duplicate keys, NUL bytes, trailing text), and the pieces every
// scenario message is made of (the source name, quoted keys, shortened values).
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

namespace heavelab::scenario_io {

using Json = nlohmann::ordered_json;

// A scenario is two levels deep; anything much deeper is hostile or a mistake.
inline constexpr int kMaxDepth = 32;

// Throws std::invalid_argument "<source>: <what>" (source shortened).
[[noreturn]] void fail(const std::string& source, const std::string& what);
// A key or value of the file, quoted and shortened, as it may appear in a message.
std::string q(std::string_view text);
// A value for a message: numbers, booleans and null as JSON, strings quoted, anything else by
// its type (a dump of a nested value is unbounded in size and recursion depth).
std::string valueText(const Json& v);
std::string typeName(const Json& v);

// nlohmann-json's parse error in a user's words: "line 3, column 7: expected ',' or '}',
// found a string", "the file is empty" (text empty or blank), without the library's tag.
std::string describeParseError(std::string_view what, std::string_view text);

// Parses one JSON value with nesting and duplicate-key checks (nlohmann-json keeps the last of
// duplicate keys silently). Throws std::invalid_argument via fail().
Json parseChecked(std::string_view text, const std::string& source);

}  // namespace heavelab::scenario_io
