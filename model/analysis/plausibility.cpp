// Plausibility checks (GUI warnings); see plausibility.h.
#include "model/analysis/plausibility.h"

#include <cmath>

namespace heavelab {

unsigned checkPlausibility(const ModelConstants& c, const Signals& s) {
    unsigned f = kPlausibleOk;
    if (std::abs(s.stroke) > 0.5 * c.strokeMax) f |= kStrokeLimit;
    if (c.p0 * c.A1 > c.capacity) f |= kOverCapacity;
    if (s.bitLoad <= 0.0) f |= kOffBottom;
    if (s.hookLoad <= 0.0 || s.lowerTension <= 0.0) f |= kStringCompression;
    return f;
}

std::vector<std::string> describePlausibility(unsigned flags) {
    std::vector<std::string> out;
    if (flags & kStrokeLimit) out.emplace_back("compensator beyond half its stroke (end stops are not modelled)");
    if (flags & kOverCapacity) out.emplace_back("static load p0*A1 exceeds the compensator capacity");
    if (flags & kOffBottom) out.emplace_back("bit off bottom (bit bounce)");
    if (flags & kStringCompression) out.emplace_back("drill string in compression (outside the model's validity)");
    return out;
}

}  // namespace heavelab
