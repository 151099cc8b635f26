// Parameter values in scenario JSON (the keys of params.h): booleans as true/false, choices by
// name, whole numbers as integers, reals as numbers, derivable keys null when derived.
#pragma once

#include <string>

#include "model/io/scenario_json.h"
#include "model/physics/params.h"

namespace heavelab::scenario_io {

// What a value of key s may be, for messages: "true/false", the key's own choices ("single" or "spectrum"), ...
std::string allowedText(const ParamSpec& s);
// Sets p's key s from v; `where` names the key in messages ("model.k6", "events[0].set.F1").
// Throws std::invalid_argument "<source>: \"<where>\" ..." on a wrong type or range.
void readValue(Params& p, const ParamSpec& s, const Json& v, const std::string& where,
               const std::string& source);
// The JSON form of p's key s (null for a derivable key left to be derived).
Json valueToJson(const Params& p, const ParamSpec& s);

}  // namespace heavelab::scenario_io
