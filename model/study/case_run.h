// One case of a sweep or operability study: a run of the parameter set (and the scenario's timed
// events, if any) to t_end with the metric window recorded, giving the metrics or
// the reason it failed. The same arithmetic as `heavelab-cli run`, so a case's metrics equal
// that run's bit for bit.
#pragma once

#include <string>
#include <vector>

#include "model/run/events.h"
#include "model/analysis/metrics.h"
#include "model/physics/params.h"

namespace heavelab::study {

struct CaseResult {
    MetricList metrics;          // metricNames order; empty when the case failed
    std::string error;           // empty = ok; else one line (not shortened)
    bool solverFailure = false;  // error came from the solver (CVODE, non-finite state)
    double wallSeconds = 0;      // wall time of the case (not part of any table)

    bool ok() const { return error.empty(); }
};

// Never throws for a bad case: balance, validation, event and solver errors become `error`
// ("simulation failed at t = 12.5 s: ..." for solver failures).
CaseResult runCase(const Params& params, const std::vector<ScenarioEvent>& events = {});

}  // namespace heavelab::study
