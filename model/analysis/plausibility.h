// Plausibility checks (GUI warnings), evaluated on one output sample:
//   |x7 - x1| > stroke_max/2 (compensator at its stroke limit, not modelled: no end stops),
//   p0 A1 > capacity (static load above the compensator rating),
//   F_c = 0 (bit off bottom), T3 <= 0 or T4 <= 0 (string in compression: outside validity).
#pragma once

#include <string>
#include <vector>

#include "model/physics/model_setup.h"
#include "model/physics/signals.h"

namespace heavelab {

enum PlausibilityFlag : unsigned {
    kPlausibleOk = 0,
    kStrokeLimit = 1u << 0,
    kOverCapacity = 1u << 1,
    kOffBottom = 1u << 2,
    kStringCompression = 1u << 3,
};

// Bitwise OR of PlausibilityFlag values for this sample.
unsigned checkPlausibility(const ModelConstants& c, const Signals& s);
// One short sentence per set flag, for a status bar or log.
std::vector<std::string> describePlausibility(unsigned flags);

}  // namespace heavelab
