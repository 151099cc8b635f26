// Checked JSON reading for scenario files (scenario_json.h): the parse callback refuses nesting
// deeper than kMaxDepth and a key repeated within one object; every echoed key or value is
// shortened (text_limits.h).
#include "model/io/scenario_json.h"

#include <set>
#include <stdexcept>
#include <vector>

#include "model/util/text_limits.h"

namespace heavelab::scenario_io {

void fail(const std::string& source, const std::string& what) {
    throw std::invalid_argument(shortenForMessage(source) + ": " + what);
}

std::string q(std::string_view text) {
    std::string s = "\"";  // appended, not operator+: GCC 12 warns falsely (-Wrestrict)
    s.append(shortenForMessage(text, kMessageFieldChars)).append("\"");
    return s;
}

std::string valueText(const Json& v) {
    if (v.is_primitive() && !v.is_string()) return shortenForMessage(v.dump(), kMessageFieldChars);
    if (v.is_string()) return q(v.get_ref<const std::string&>());
    return std::string("(") + v.type_name() + ")";
}

std::string typeName(const Json& v) { return v.type_name(); }

namespace {

// What nlohmann-json names, in a user's words.
std::string foundText(std::string_view token) {
    if (token == "end of input") return "the end of the file";
    if (token == "string literal") return "a string";
    if (token == "number literal") return "a number";
    if (token == "literal") return "a value";
    return std::string(token);  // a quoted character such as '}'
}

std::string expectedText(std::string_view context, std::string_view token) {
    if (context == "object" && token == "'}'") return "',' or '}'";
    if (context == "array" && token == "']'") return "',' or ']'";
    if (context == "object key") return "a key in double quotes";
    if (token == "'[', '{', or a literal") return "a value";
    if (token == "end of input") return "the end of the file";
    return std::string(token);
}

}  // namespace

std::string describeParseError(std::string_view what, std::string_view text) {
    if (text.find_first_not_of(" \t\r\n") == std::string_view::npos) return "the file is empty";
    // "[json.exception.parse_error.101] parse error at line 3, column 7: syntax error while
    //  parsing object - unexpected string literal; expected '}'"
    std::string where;
    if (const auto at = what.find(" at line "); at != std::string_view::npos) {
        const auto colon = what.find(": ", at);
        where = std::string(what.substr(at + 4, colon - at - 4)) + ": ";
        what = colon == std::string_view::npos ? std::string_view() : what.substr(colon + 2);
    } else if (const auto bracket = what.find("] "); bracket != std::string_view::npos) {
        what = what.substr(bracket + 2);  // e.g. "number overflow parsing '1e999'"
        return shortenForMessage(what, kMessageFieldChars * 2);
    }
    std::string_view context;
    if (what.starts_with("syntax error while parsing ")) {
        const auto dash = what.find(" - ");
        context = what.substr(27, dash - 27);
        what = dash == std::string_view::npos ? std::string_view() : what.substr(dash + 3);
    }
    std::string found, expected, detail;
    while (!what.empty()) {
        const auto semi = what.find("; ");
        const std::string_view part = what.substr(0, semi);
        what = semi == std::string_view::npos ? std::string_view() : what.substr(semi + 2);
        if (part.starts_with("unexpected ")) found = foundText(part.substr(11));
        else if (part.starts_with("expected ")) expected = expectedText(context, part.substr(9));
        else if (part == "invalid literal") detail = "not a JSON value (a number, a string in double quotes, true, false, null, an object or an array)";
        else if (part.starts_with("invalid string: ")) detail = "in a string: " + std::string(part.substr(16));
        else if (part.starts_with("invalid number")) detail = "not a valid number";
        else if (!part.starts_with("last read")) detail = std::string(part);
    }
    if (expected == "the end of the file") return where + "text after the end of the JSON value";
    std::string out = where;
    if (!detail.empty()) out += detail;
    else if (!expected.empty()) out += "expected " + expected + (found.empty() ? "" : ", found " + found);
    else out += found.empty() ? "malformed JSON" : "unexpected " + found;
    return shortenForMessage(out, kMessageFieldChars * 2);
}

Json parseChecked(std::string_view text, const std::string& source) {
    // nlohmann-json's lexer takes a NUL byte for the end of the input, so "{...}\0garbage"
    // would pass as valid; no JSON text contains a raw NUL
    if (const auto nul = text.find('\0'); nul != std::string_view::npos)
        fail(source, "malformed JSON: NUL byte at offset " + std::to_string(nul));
    std::vector<std::set<std::string>> keysOfOpenObjects;
    auto cb = [&](int depth, Json::parse_event_t ev, Json& parsed) -> bool {
        using E = Json::parse_event_t;
        switch (ev) {
            case E::object_start:
            case E::array_start:
                if (depth >= kMaxDepth)
                    fail(source, "malformed JSON: nested deeper than " + std::to_string(kMaxDepth) +
                                     " levels");
                if (ev == E::object_start) keysOfOpenObjects.emplace_back();
                break;
            case E::object_end:
                if (!keysOfOpenObjects.empty()) keysOfOpenObjects.pop_back();
                break;
            case E::key:
                if (!keysOfOpenObjects.empty() &&
                    !keysOfOpenObjects.back().insert(parsed.get<std::string>()).second)
                    fail(source, "duplicate key " + q(parsed.get_ref<const std::string&>()) +
                                     " (each key may appear once per object)");
                break;
            default: break;
        }
        return true;
    };
    try {
        // strict: the whole text must be one JSON value (trailing text is an error)
        return Json::parse(text.begin(), text.end(), cb, true, false);
    } catch (const nlohmann::json::exception& e) {  // parse errors, number overflow
        fail(source, describeParseError(e.what(), text));
    }
}

}  // namespace heavelab::scenario_io
