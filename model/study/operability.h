// An operability study: JONSWAP runs of one scenario for every (Hs, Tp, seed) of a
// grid, summarised per (Hs, Tp) cell against a pass criterion on one metric.
//
// Cases are numbered row-major, Hs outer, Tp middle, seed inner:
//   case k = (i_hs * n_tp + i_tp) * N + j,   seed s_j = base seed of the scenario + j, j = 0..N-1
// From a scatter diagram (scatter_diagram.h) the grid is the diagram's and only the cells run
// (p > 0 and p >= the minimum probability) are numbered, in the same order: case k is seed j of
// the (k / N)-th cell run.
// so seed j = 0 is the scenario's own sea: the cell (Hs 1.2 m, Tp 10 s) of a J1 study with
// j = 0 is exactly `heavelab-cli run --preset J1`.
// Cell summary over the N seeds of a cell (failed runs excluded from mean and worst):
//   mean = (1/n_ok) sum KPI_j,  worst = max_j KPI_j for KPI <= value (min_j for KPI >= value),
//   pass = every run ok and worst passes,  margin = value - worst (<=) or worst - value (>=),
//   in the KPI's unit: > 0 passes with room, < 0 fails by that much,
//   spread = max_j KPI_j - min_j KPI_j, passing seeds = #{j : run ok and KPI_j passes}.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "model/run/events.h"
#include "model/physics/params.h"
#include "model/study/case_run.h"
#include "model/study/runner.h"
#include "model/study/scatter_diagram.h"
#include "model/study/shard.h"

namespace heavelab::study {

struct Criterion {
    std::string kpi;     // metric name (metricNames)
    bool atMost = true;  // true: KPI <= value passes; false: KPI >= value passes
    double value = 0;
    std::string text() const;  // "bit_pp_kN<=10"
    bool passes(double v) const { return atMost ? v <= value : v >= value; }
    // value - v (<=) or v - value (>=): positive = passes with that margin (KPI unit)
    double margin(double v) const { return atMost ? value - v : v - value; }
};
// "KPI<=VALUE" or "KPI>=VALUE"; throws std::invalid_argument "<field> '<text>': ..." naming the
// allowed KPIs.
Criterion parseCriterion(const std::string& text, const std::vector<std::string>& kpis,
                         const std::string& field = "--criterion");

inline constexpr long kMaxSeeds = 1000000;
inline constexpr std::size_t kMaxStudyCases = 100000000;

struct StudyCase {
    std::size_t index = 0;
    double hs = 0, tp = 0;  // m, s
    std::uint64_t seed = 0;
};

struct OperabilityStudy {
    Params base;  // the resolved scenario (heave_type forced to jonswap by makeOperabilityStudy)
    std::vector<ScenarioEvent> events;  // the scenario's timed events, applied in every case
    std::vector<double> hs, tp;         // m, s
    long seeds = 1;
    Criterion criterion;
    // From a scatter diagram: p per grid cell (row-major hs x tp), the grid cells run
    // (ascending), the diagram's period row when it states Tz, and where it came from.
    std::vector<double> probability;
    std::vector<std::size_t> runCells;
    std::vector<double> tz;  // s, empty for a Tp diagram
    std::string scatterName;
    double minProbability = 0;

    bool fromScatter() const { return !probability.empty(); }
    std::size_t gridCells() const { return hs.size() * tp.size(); }
    std::size_t cellCount() const { return fromScatter() ? runCells.size() : gridCells(); }
    std::size_t caseCount() const { return cellCount() * static_cast<std::size_t>(seeds); }
    // p of the cell (hs, tp) of the grid (1 / grid cells without a scatter diagram).
    double cellProbability(double hs, double tp) const;
    std::uint64_t baseSeed() const { return static_cast<std::uint64_t>(base[P::seed]); }
    StudyCase at(std::size_t index) const;
    Params paramsFor(const StudyCase& c) const;
    std::string definitionLine() const;  // one-line JSON, deterministic
    std::string id() const;              // 16 hex digits of FNV-1a 64 of definitionLine()
    std::vector<std::string> metricColumns() const;  // metricNames(sub_on)
};

// What a study is made of, as typed (CLI flags or GUI fields).
struct OperabilityRequest {
    std::string hs;  // "a:b:n" or "v1,v2,..." (m)
    std::string tp;  // the same (s)
    long seeds = 1;  // [1, kMaxSeeds], and seed + seeds - 1 within the seed range
    std::string criterion = "bit_pp_kN<=10";
    // A scatter diagram replaces hs and tp (they must then be empty): its grid, its cells with
    // p > 0 and p >= minProbability run.
    const ScatterDiagram* scatter = nullptr;
    double minProbability = 0;  // [0, 1)
    double duration = 0;        // s; > 0 sets t_end = t_win0 + duration, 0 keeps t_end
};
// Field names used in messages (the CLI's flags by default; a GUI passes its labels).
struct OperabilityFields {
    std::string hs = "--hs", tp = "--tp", seeds = "--seeds", criterion = "--criterion";
    std::string minProbability = "--min-probability", duration = "--duration";
};
// Builds and checks a study over `base` (heave_type set to jonswap): axes in the ranges of Hs
// and Tp, seeds, criterion, at most kMaxStudyCases cases, every cell's parameter set valid and
// the static balance possible (one probe Simulation). Throws std::invalid_argument, one line
// naming the field and the allowed range.
OperabilityStudy makeOperabilityStudy(const Params& base, const std::vector<ScenarioEvent>& events,
                                      const OperabilityRequest& request,
                                      const OperabilityFields& fields = {});

struct OperabilityCaseResult {
    StudyCase c;
    CaseResult result;
};
// Runs the cases of `range` (shardRange, or {0, caseCount()} for all) with runCases; onResult
// and progress as in runSweep (Progress::index range-relative). Returns the finished cases in
// case order (all of them unless cancelled; *summary says how many).
std::vector<OperabilityCaseResult> runOperability(
    const OperabilityStudy& study, const RunControl& control, CaseRange range,
    const std::function<void(const OperabilityCaseResult&)>& onResult = {},
    RunSummary* summary = nullptr);

// One case as the summary needs it (from a run, or read back from a CSV).
struct CaseKpi {
    double hs = 0, tp = 0;
    std::optional<double> kpi;  // absent when the case failed
};
std::vector<CaseKpi> caseKpis(const std::vector<OperabilityCaseResult>& results,
                              const Criterion& criterion);

// One (Hs, Tp) cell of the table.
struct CellSummary {
    double hs = 0, tp = 0;       // m, s
    std::size_t seeds = 0;       // cases of the cell (runs that failed included)
    std::size_t failedRuns = 0;  // cases without a KPI
    std::size_t passingSeeds = 0;  // runs that worked and pass the criterion
    std::optional<double> mean;  // over the runs that worked; absent if none did
    std::optional<double> worst;
    std::optional<double> spread;  // max - min over the runs that worked
    bool pass = false;             // no failed run and worst passes
    std::optional<double> margin;  // criterion.margin(worst); absent if no run worked
};
// Cells in case order (Hs outer, Tp inner): the runs of consecutive cases with equal (hs, tp).
std::vector<CellSummary> summariseCells(const std::vector<CaseKpi>& cases,
                                        const Criterion& criterion);

}  // namespace heavelab::study
