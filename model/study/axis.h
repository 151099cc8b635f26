// Swept axes of a study: the values one parameter takes.
//   linear  "key=a:b:n":      v_i = a + (b - a) i / (n - 1),             i = 0..n-1
//   log     "key=a:b:n:log":  v_i = a (b / a)^(i / (n - 1))                (a, b > 0)
//   list    "key=v1,v2,...":  as typed (numbers, true/false, choice names)
// In both spacings the end points are exactly a and b (not as the formulas round them), and n = 1
// gives a. Values are in the parameter's SI unit (`heavelab-cli params`).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "model/physics/params.h"

namespace heavelab::study {

// Upper bound on a sweep's case count, so a typo like 1:2:1e9 fails fast instead of allocating
// for ever.
inline constexpr std::size_t kMaxSweepCases = 10'000'000;

// One swept parameter. Values are text, applied with Params::setFromString, so a sweep accepts
// exactly what --set accepts; a spaced axis makes its i-th text when asked (shortest round-trip,
// formatValue, so the text gives back the double exactly) and holds no list, so an axis of
// kMaxSweepCases values costs no memory.
class SweepAxis {
  public:
    SweepAxis() = default;
    // the values as typed (a list axis)
    SweepAxis(const ParamSpec& spec, std::vector<std::string> texts);
    // n values from a to b (n >= 1; log needs a, b > 0: the parsers check)
    SweepAxis(const ParamSpec& spec, double a, double b, long n, bool log);

    const ParamSpec* spec = nullptr;

    std::size_t size() const;
    std::string text(std::size_t i) const;   // i < size()
    std::vector<std::string> texts() const;  // every text (for short axes: a GUI, a test)

  private:
    std::vector<std::string> listed_;  // a list axis
    double a_ = 0, b_ = 0;             // a spaced axis: n_ values from a_ to b_
    long n_ = 0;
    bool log_ = false;
};

// "key=a:b:n", "key=a:b:n:log" (also ":lin") or "key=v1,v2,...". Throws std::invalid_argument
// "<field> '<text>': <why>" (unknown key, malformed spec, n < 1 or > kMaxSweepCases, log with
// a non-positive end point). Does not range-check the values (checkAxisValues does).
SweepAxis parseSweepAxis(const std::string& text, const std::string& field = "--param");
// The same from numbers (a GUI's range editor): n values from a to b, linear or log. Throws
// std::invalid_argument naming the key for n outside [1, kMaxSweepCases] or log with a <= 0.
SweepAxis rangeAxis(const ParamSpec& spec, double a, double b, long n, bool log);
// Value i of n from a to b, linear or geometric, with the end points exact (n >= 1, i < n).
double spacedValue(double a, double b, long n, bool log, long i);
// All n of them.
std::vector<double> spacedValues(double a, double b, long n, bool log);
// Every value of the axis accepted by the parameter's range on top of `base`; throws
// std::invalid_argument "<field> '<text>': parameter 'k6' = -1 is outside ...".
void checkAxisValues(const SweepAxis& axis, const Params& base, const std::string& field,
                     const std::string& text);

// A numeric study axis (Hs, Tp of an operability study): "a:b:n" (linear, end points exact,
// n = 1 needs a = b) or "v1,v2,...", every value inside the range of `spec`, at most
// kMaxStudyAxisValues values. Throws std::invalid_argument naming `field`, e.g.
// "--hs '0:20:3': value 20 is outside the allowed range [0, 10] m".
inline constexpr long kMaxStudyAxisValues = 10000;
std::vector<double> parseNumberAxis(const std::string& text, const std::string& field,
                                    const ParamSpec& spec);

}  // namespace heavelab::study
