#include "model/analysis/metric_text.h"

#include <nlohmann/json.hpp>

namespace heavelab {

// The same serialiser as run's `metricsJson(...).dump(2)`: one number dumped alone is
// byte-identical to that number inside the object (nlohmann formats numbers independently of
// the indentation).
std::string metricText(double value) { return nlohmann::ordered_json(value).dump(); }

}  // namespace heavelab
