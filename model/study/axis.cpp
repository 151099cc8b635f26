// Swept and numeric study axes; spacing and formats in axis.h.
#include "model/study/axis.h"

#include <cmath>
#include <stdexcept>

#include "model/util/text_limits.h"
#include "model/study/text_parse.h"

namespace heavelab::study {
namespace {

using detail::parseFiniteDouble;
using detail::parseWholeLong;
using detail::split;
using detail::trim;

std::invalid_argument bad(const std::string& field, const std::string& text,
                          const std::string& why) {
    return std::invalid_argument(field + " '" + text + "': " + why);
}

}  // namespace

double spacedValue(double a, double b, long n, bool log, long i) {
    // end points exactly as typed, not as rounded by pow
    if (i == 0) return a;
    if (i == n - 1) return b;
    const double f = static_cast<double>(i) / static_cast<double>(n - 1);
    // a (b/a)^f: one rounding in b/a, pow correctly rounded, so the decades of a decade
    // sweep come out exact (1e3:1e5:3 gives 1e4, not 9999.999999999995)
    return log ? a * std::pow(b / a, f) : a + f * (b - a);
}

std::vector<double> spacedValues(double a, double b, long n, bool log) {
    std::vector<double> v;
    for (long i = 0; i < n; ++i) v.push_back(spacedValue(a, b, n, log, i));
    return v;
}

SweepAxis::SweepAxis(const ParamSpec& s, std::vector<std::string> texts)
    : spec(&s), listed_(std::move(texts)) {}

SweepAxis::SweepAxis(const ParamSpec& s, double a, double b, long n, bool log)
    : spec(&s), a_(a), b_(b), n_(n), log_(log) {}

std::size_t SweepAxis::size() const {
    return n_ > 0 ? static_cast<std::size_t>(n_) : listed_.size();
}

std::string SweepAxis::text(std::size_t i) const {
    if (n_ <= 0) return listed_[i];
    return formatValue(spacedValue(a_, b_, n_, log_, static_cast<long>(i)));
}

std::vector<std::string> SweepAxis::texts() const {
    std::vector<std::string> t;
    t.reserve(size());
    for (std::size_t i = 0; i < size(); ++i) t.push_back(text(i));
    return t;
}

SweepAxis parseSweepAxis(const std::string& text, const std::string& field) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw std::invalid_argument(field + ": expected key=value, got '" +
                                    shortenForMessage(text, kMessageFieldChars) + "'");
    const std::string key = text.substr(0, eq);
    const std::string spec = text.substr(eq + 1);
    const ParamSpec* param = findParam(key);
    if (param == nullptr)
        throw bad(field, text, "unknown parameter '" + key + "' (heavelab-cli params lists them)");
    if (spec.find(':') != std::string::npos) {
        const auto parts = split(spec, ':');
        const bool shapeOk = parts.size() == 3 || parts.size() == 4;
        const auto pa = shapeOk ? parseFiniteDouble(trim(parts[0])) : std::nullopt;
        const auto pb = shapeOk ? parseFiniteDouble(trim(parts[1])) : std::nullopt;
        const auto pn = shapeOk ? parseWholeLong(trim(parts[2])) : std::nullopt;
        if (!pa || !pb || !pn ||
            (parts.size() == 4 && trim(parts[3]) != "log" && trim(parts[3]) != "lin"))
            throw bad(field, text, "expected a:b:n, a:b:n:log or v1,v2,...");
        const double a = pa.value(), b = pb.value();
        const long n = pn.value();
        if (n < 1) throw bad(field, text, "the number of values n must be at least 1");
        if (static_cast<std::size_t>(n) > kMaxSweepCases)
            throw bad(field, text,
                      std::string("the number of values n must be at most ")
                          .append(std::to_string(kMaxSweepCases)));
        const bool log = parts.size() == 4 && trim(parts[3]) == "log";
        if (log && (a <= 0 || b <= 0))
            throw bad(field, text, "log spacing needs positive end points");
        return SweepAxis(*param, a, b, n, log);
    }
    std::vector<std::string> values;
    for (const auto& part : split(spec, ',')) {
        const auto v = trim(part);
        if (v.empty()) throw bad(field, text, "empty value in the list");
        values.push_back(v);
    }
    return SweepAxis(*param, std::move(values));
}

SweepAxis rangeAxis(const ParamSpec& spec, double a, double b, long n, bool log) {
    const std::string what = std::string(spec.key) + " range";
    if (n < 1 || static_cast<std::size_t>(n) > kMaxSweepCases)
        throw std::invalid_argument(what + ": the number of values " + std::to_string(n) +
                                    " must be in [1, " + std::to_string(kMaxSweepCases) + "]");
    if (!std::isfinite(a) || !std::isfinite(b))
        throw std::invalid_argument(what + ": the end points must be finite numbers");
    if (log && (a <= 0 || b <= 0))
        throw std::invalid_argument(what + ": log spacing needs positive end points");
    return SweepAxis(spec, a, b, n, log);
}

void checkAxisValues(const SweepAxis& axis, const Params& base, const std::string& field,
                     const std::string& text) {
    Params p = base;  // each value replaces the one before: one key, checked alone
    for (std::size_t i = 0; i < axis.size(); ++i) {
        try {
            p.setFromString(axis.spec->key, axis.text(i));
        } catch (const std::invalid_argument& e) {
            throw bad(field, text, e.what());
        }
    }
}

std::vector<double> parseNumberAxis(const std::string& text, const std::string& field,
                                    const ParamSpec& spec) {
    // appended, not "[" + str: GCC 12 -Wrestrict false positive
    std::string range("[");
    range.append(formatValue(spec.min)).append(", ").append(formatValue(spec.max)).append("] ");
    range.append(spec.unit);
    std::vector<double> values;
    const auto colon = split(text, ':');
    if (colon.size() == 3) {
        const auto a = parseFiniteDouble(colon[0]);
        const auto b = parseFiniteDouble(colon[1]);
        const auto n = parseWholeLong(colon[2]);
        if (!a || !b)
            throw bad(field, text,
                      "expected a:b:n with numbers a, b (allowed range " + range + ")");
        if (!n || *n < 1 || *n > kMaxStudyAxisValues)
            throw bad(
                field, text,
                "n must be a whole number in [1, " + std::to_string(kMaxStudyAxisValues) + "]");
        if (*n == 1 && *a != *b) throw bad(field, text, "n = 1 needs a = b");
        for (long i = 0; i < *n; ++i)
            values.push_back(i == *n - 1 ? *b
                                         : *a + (*b - *a) * static_cast<double>(i) /
                                                    static_cast<double>(*n - 1));
    } else if (colon.size() == 1) {
        for (const auto& item : split(text, ',')) {
            const auto v = parseFiniteDouble(item);
            if (!v)
                throw bad(field, text,
                          "'" + item + "' is not a number (expected a:b:n or v1,v2,...)");
            values.push_back(*v);
        }
        if (static_cast<long>(values.size()) > kMaxStudyAxisValues)
            throw bad(field, text, "at most " + std::to_string(kMaxStudyAxisValues) + " values");
    } else {
        throw bad(field, text, "expected a:b:n or v1,v2,...");
    }
    for (double v : values)
        if (!(v >= spec.min && v <= spec.max))
            throw bad(field, text,
                      "value " + formatValue(v) + " is outside the allowed range " + range);
    return values;
}

}  // namespace heavelab::study
