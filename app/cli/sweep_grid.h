// The case list of `heavelab-cli sweep`: one or two swept parameters, their value lists, the
// row-major cartesian product (first parameter outer) and the contiguous shard slices.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/params.h"

namespace heavelab::cli {

// One swept parameter. Values are kept as text and applied with Params::setFromString, so a
// sweep accepts exactly what --set accepts (numbers, true/false, choice names).
struct SweepAxis {
    const ParamSpec* spec = nullptr;
    std::vector<std::string> values;
};

// "key=a:b:n" (n values, linear), "key=a:b:n:log" (geometric), "key=v1,v2,..." (list).
// Throws CliError(kBadInput) with the offending text. Does not range-check the values.
SweepAxis parseSweepAxis(const std::string& text);
// Linear or geometric spacing with the end points exact (n >= 1).
std::vector<double> spacedValues(double a, double b, long n, bool log);

std::size_t caseCount(const std::vector<SweepAxis>& axes);
// Value index on each axis of case `index` (row-major: the last axis varies fastest).
std::vector<std::size_t> caseCoordinates(const std::vector<SweepAxis>& axes, std::size_t index);

// --shard i/N, 1-based.
struct Shard {
    long index = 1;
    long count = 1;
};
Shard parseShard(const std::string& text);  // throws CliError(kBadInput)
struct CaseRange {
    std::size_t begin = 0;
    std::size_t end = 0;  // exclusive
};
// The i-th of N contiguous, near-equal slices of [0, total); together they cover it once.
CaseRange shardRange(std::size_t total, Shard shard);

}  // namespace heavelab::cli
