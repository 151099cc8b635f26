// Parameter values in scenario JSON (scenario_values.h). Range checks are Params' own; their
// messages are prefixed with the file and the key.
#include "model/io/scenario_values.h"

#include <stdexcept>

#include "model/util/text_limits.h"

namespace heavelab::scenario_io {

std::string allowedText(const ParamSpec& s) {
    switch (s.kind) {
        case ParamKind::kBool: return "true/false";
        case ParamKind::kChoice: return choicesText(s.id);  // each choice key its own
        case ParamKind::kInt: return "a whole number";
        case ParamKind::kReal: return s.derivable ? "a number or null (derived)" : "a number";
    }
    return "?";
}

void readValue(Params& p, const ParamSpec& s, const Json& v, const std::string& where,
               const std::string& source) {
    try {
        if (v.is_null()) {
            if (!s.derivable)
                fail(source, q(where) + " is null, but it must be " + allowedText(s));
            p.unset(s.id);
            return;
        }
        switch (s.kind) {
            case ParamKind::kBool:
                if (v.is_boolean()) return p.set(s.id, v.get<bool>() ? 1.0 : 0.0);
                if (v.is_number()) return p.set(s.id, v.get<double>());
                break;
            case ParamKind::kChoice:
                if (v.is_string()) return p.setFromString(s.key, v.get<std::string>());
                break;
            case ParamKind::kInt:
            case ParamKind::kReal:
                if (v.is_number()) return p.set(s.id, v.get<double>());
                break;
        }
        fail(source, q(where) + " has type " + typeName(v) + ", expected " + allowedText(s));
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        if (msg.rfind(shortenForMessage(source) + ":", 0) == 0) throw;
        fail(source, q(where) + ": " + msg);
    }
}

Json valueToJson(const Params& p, const ParamSpec& s) {
    if (s.derivable && !p.isSet(s.id)) return nullptr;
    const double v = p[s.id];
    switch (s.kind) {
        case ParamKind::kBool: return v != 0.0;
        case ParamKind::kChoice: return std::string(paramChoices(s.id)[static_cast<std::size_t>(v)]);
        case ParamKind::kInt: return static_cast<long long>(v);
        case ParamKind::kReal: return v;
    }
    return nullptr;
}

}  // namespace heavelab::scenario_io
