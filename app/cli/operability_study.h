// The study of `heavelab-cli operability` and `heavelab-cli merge`: the case list over
// (Hs, Tp, seed), the seed convention, the shard slices, the criterion, the CSV format with its
// study identity, and the per-cell summary.
//
// Cases are numbered row-major, Hs outer, Tp middle, seed inner:
//   case k = (i_hs * n_tp + i_tp) * N + j,   seed s_j = base seed of the scenario + j, j = 0..N-1
// so seed j = 0 is the scenario's own sea: the cell (Hs 1.2 m, Tp 10 s) of a J1 study with
// j = 0 is exactly `heavelab-cli run --preset J1`.
// Shard i/N (1 <= i <= N) holds the contiguous block [floor(T (i-1)/N), floor(T i/N)) of the T
// cases (exact integer arithmetic), so the shards in order are the unsharded case list.
//
// CSV (one row per case, case order):
//   # heavelab-cli operability 1
//   # study: <16 hex digits, FNV-1a 64 of the definition line>
//   # definition: {"scenario": {...every key...}, "hs_m": [...], "tp_s": [...], "seeds": N, ...}
//   # criterion: bit_pp_kN<=10
//   # shard: i/N (cases b..e-1 of T)
//   case,hs_m,tp_s,seed,<spec 12.3 metrics>,error
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "model/params.h"

namespace heavelab::cli {

inline constexpr const char* kOperabilityMagic = "# heavelab-cli operability 1";

struct Criterion {
    std::string kpi;     // spec 12.3 metric name
    bool atMost = true;  // true: KPI <= value passes; false: KPI >= value passes
    double value = 0;
    std::string text() const;  // "bit_pp_kN<=10"
    bool passes(double v) const { return atMost ? v <= value : v >= value; }
};
// "KPI<=VALUE" or "KPI>=VALUE"; throws CliError(kBadInput) naming --criterion and the allowed KPIs.
Criterion parseCriterion(const std::string& text, const std::vector<std::string>& kpis);

// "a:b:n" (n values, end points exact) or "v1,v2,..."; every value checked against the range
// of `spec`. Throws CliError(kBadInput) naming `flag` and the allowed range.
std::vector<double> parseStudyAxis(const std::string& text, const std::string& flag,
                                   const ParamSpec& spec);

struct StudyShard {
    long index = 1;  // 1-based
    long count = 1;
};
StudyShard parseStudyShard(const std::string& text);  // throws CliError(kBadInput)
struct CaseBlock {
    std::size_t begin = 0, end = 0;  // [begin, end)
};
CaseBlock shardBlock(std::size_t total, StudyShard shard);

struct StudyCase {
    std::size_t index = 0;
    double hs = 0, tp = 0;
    std::uint64_t seed = 0;
};

struct Study {
    Params base;  // the resolved scenario (heave_type forced to jonswap)
    std::vector<double> hs, tp;
    long seeds = 1;
    Criterion criterion;

    std::size_t caseCount() const {
        return hs.size() * tp.size() * static_cast<std::size_t>(seeds);
    }
    std::uint64_t baseSeed() const { return static_cast<std::uint64_t>(base[P::seed]); }
    StudyCase at(std::size_t index) const;
    Params paramsFor(const StudyCase& c) const;
    std::string definitionLine() const;  // one-line JSON, deterministic
    std::string id() const;              // 16 hex digits of FNV-1a 64 of definitionLine()
    std::vector<std::string> metricColumns() const;
};

// The comment lines and the column header of a CSV holding the cases of `block`.
std::string studyCsvHeader(const Study& s, StudyShard shard, CaseBlock block);

// One case as the summary needs it (from a run or read back from a CSV).
struct CaseKpi {
    std::string hs, tp;         // column text
    std::optional<double> kpi;  // absent when the case failed
};
// Per (Hs, Tp) cell in case order: seeds, mean and worst of the KPI, PASS/FAIL (worst against the
// criterion; a failed case fails its cell). Cells are the runs of equal (hs, tp) text.
void printCellSummary(std::ostream& out, const std::vector<CaseKpi>& cases, const Criterion& c);

std::string fnv1a64Hex(const std::string& text);

}  // namespace heavelab::cli
