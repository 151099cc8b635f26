// The study identity of a study CSV, so `heavelab-cli merge` can join shards of one study and
// refuse anything else. Lines before the column header:
//   # heavelab-cli operability 1          | # heavelab-cli sweep 1          (the magic line)
//   # study: <16 hex digits, FNV-1a 64 of the definition line>
//   # definition: <one-line JSON: every scenario key, the grid, the case order>
//   # criterion: bit_pp_kN<=10            (operability only)
//   # shard: i/N, cases [b, e) of T
// then the column line and one row per case, case order, first field the global case index.
// FNV-1a 64: h = 0xcbf29ce484222325; per byte h = (h xor byte) * 0x100000001b3 (mod 2^64).
#pragma once

#include <string>

#include "model/study/operability.h"
#include "model/study/shard.h"
#include "model/study/sweep.h"

namespace heavelab::study {

inline constexpr const char* kOperabilityMagic = "# heavelab-cli operability 1";
inline constexpr const char* kSweepMagic = "# heavelab-cli sweep 1";

std::string fnv1a64Hex(const std::string& text);

// "# shard: i/N, cases [b, e) of T"
std::string shardLine(Shard shard, CaseRange range, std::size_t total);

// The comment lines and the column header of a CSV holding the cases `range` of the study.
std::string operabilityCsvHeader(const OperabilityStudy& s, Shard shard, CaseRange range);
// The comment lines only: a sweep without --shard writes no identity (a plain table).
std::string sweepIdentityHeader(const Sweep& s, Shard shard, CaseRange range);
// "case,<swept keys>,<metric columns>,status"
std::string sweepColumnLine(const Sweep& s);

// One data row each, with '\n'. Numbers shortest round-trip (formatValue); a failed sweep case
// has empty metric cells and its (shortened, quoted) error as status, an operability case its
// error in the last column (empty when ok).
std::string sweepCsvRow(const Sweep& s, const SweepCaseResult& r);
std::string operabilityCsvRow(const OperabilityStudy& s, const OperabilityCaseResult& r);
// RFC 4180: the text as is when it holds no comma, quote or line break, else quoted.
std::string csvField(const std::string& text);
std::string csvQuote(const std::string& text);

}  // namespace heavelab::study
