// A parameter sweep: a base scenario (parameters and timed events) and one or two swept axes
// (axis.h). The case grid is the cartesian product, row-major: the first axis is the outer loop,
// the last varies fastest, so with n_k values on axis k
//   case index = (c_0 n_1 + c_1) n_2 + c_2 ...,   c_k = the value index on axis k.
// Case i runs base with axis k's value c_k(i) applied (Params::setFromString) and gives the
// metrics (case_run.h). The study identity (definitionLine / id) is what `heavelab-cli
// merge` compares between sweep shards.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "model/run/events.h"
#include "model/physics/params.h"
#include "model/study/axis.h"
#include "model/study/case_run.h"
#include "model/study/runner.h"
#include "model/study/shard.h"

namespace heavelab::study {

inline constexpr std::size_t kMaxSweepAxes = 2;

// Cases of the grid; 0 without axes. Throws std::invalid_argument when above kMaxSweepCases.
std::size_t caseCount(const std::vector<SweepAxis>& axes);
// Value index on each axis of case `index` (row-major: the last axis varies fastest).
std::vector<std::size_t> caseCoordinates(const std::vector<SweepAxis>& axes, std::size_t index);

struct Sweep {
    Params base;                        // the resolved scenario's parameters
    std::vector<ScenarioEvent> events;  // its timed events (empty for most scenarios)
    std::vector<SweepAxis> axes;        // 1..kMaxSweepAxes, distinct keys

    std::size_t caseCount() const { return study::caseCount(axes); }
    std::vector<std::size_t> coordinates(std::size_t index) const {
        return caseCoordinates(axes, index);
    }
    // base with case `index`'s values applied; throws std::invalid_argument if one is refused.
    Params paramsFor(std::size_t index) const;
    // The swept values of case `index` as typed on the axes: "k6=1e+06 k_bs=10000".
    std::string label(std::size_t index) const;
    // One-line JSON, deterministic: every key of the scenario, its events, the axes (keys and
    // value texts) and the case order. Equal definitions = the same cases and the same table.
    std::string definitionLine() const;
    std::string id() const;  // 16 hex digits of FNV-1a 64 of definitionLine()
    // Every metric name, sub-only ones included, so every case and shard has the same columns.
    std::vector<std::string> metricColumns() const;
};

// Builds and checks a sweep from axis texts ("k6=1e6:2e6:5"): at most kMaxSweepAxes axes, each
// key once, every value inside its parameter's range on top of base, at most kMaxSweepCases
// cases. Throws std::invalid_argument "<field> ...: ..." (one line, names the axis and range).
Sweep makeSweep(const Params& base, const std::vector<ScenarioEvent>& events,
                const std::vector<std::string>& axisTexts, const std::string& field = "--param");
// The same checks for a sweep built from rangeAxis() (a GUI); field names it in messages.
void checkSweep(const Sweep& sweep, const std::string& field = "sweep");

// One finished case with the values that define it.
struct SweepCaseResult {
    std::size_t index = 0;                 // global case index
    std::vector<std::size_t> coordinates;  // value index per axis
    std::vector<double> values;            // the swept parameters' values (SI; choice = index)
    std::vector<std::string> valueTexts;   // the same as table text (choice names as names)
    CaseResult result;                     // metrics or error
};

// Runs case `index` (never throws for a bad case: a refused value is the case's error).
SweepCaseResult runSweepCase(const Sweep& sweep, std::size_t index);

struct SweepRun {
    std::vector<SweepCaseResult> cases;  // the finished cases of `range`, in case order
    RunSummary summary;
};
// Runs the cases of `range` (default: all; shardRange gives a shard's) with runCases. onResult
// (may be empty) is called on the calling thread in case order, as each result becomes
// available in order (runCases' deliver); the same results are also returned. Safe to call from
// a GUI's worker thread; see RunControl for progress and cancel. Progress counts the cases of
// `range` (Progress::index is range-relative: the case is range.begin + index).
SweepRun runSweep(const Sweep& sweep, const RunControl& control, CaseRange range,
                  const std::function<void(const SweepCaseResult&)>& onResult = {});
SweepRun runSweep(const Sweep& sweep, const RunControl& control);

}  // namespace heavelab::study
