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
        fail(source, "malformed JSON: " + shortenForMessage(e.what()));
    }
}

}  // namespace heavelab::scenario_io
