// Text of a metric value exactly as `heavelab-cli run` prints it in its metrics JSON:
// nlohmann-json's number serialisation (shortest round-trip digits, "1.0" for whole numbers,
// "null" for NaN = empty window). No equations; the values come from metrics.h (units there:
// kN, m, mm, fractions). Used by the GUI's report so that every number in it is the CLI's.
#pragma once

#include <string>

namespace heavelab {

std::string metricText(double value);

}  // namespace heavelab
