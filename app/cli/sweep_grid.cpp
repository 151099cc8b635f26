#include "sweep_grid.h"

#include <charconv>
#include <cmath>

#include "cli_common.h"

namespace heavelab::cli {
namespace {

// Upper bound on a sweep, so a typo like 1:2:1e9 fails fast instead of allocating forever.
constexpr std::size_t kMaxCases = 10'000'000;

CliError badAxis(const std::string& text, const std::string& why) {
    return CliError(ExitCode::kBadInput, "--param '" + text + "': " + why);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const auto pos = s.find(sep, start);
        parts.push_back(s.substr(start, pos - start));
        if (pos == std::string::npos) return parts;
        start = pos + 1;
    }
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return {};
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool parseDouble(const std::string& s, double& v) {
    const char* e = s.data() + s.size();
    auto r = std::from_chars(s.data(), e, v);
    return !s.empty() && r.ec == std::errc() && r.ptr == e && std::isfinite(v);
}

bool parseLong(const std::string& s, long& v) {
    const char* e = s.data() + s.size();
    auto r = std::from_chars(s.data(), e, v);
    return !s.empty() && r.ec == std::errc() && r.ptr == e;
}

}  // namespace

std::vector<double> spacedValues(double a, double b, long n, bool log) {
    std::vector<double> v;
    for (long i = 0; i < n; ++i) {
        const double f = n == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(n - 1);
        v.push_back(log ? std::exp(std::log(a) + f * (std::log(b) - std::log(a)))
                        : a + f * (b - a));
    }
    // end points exactly as typed, not as rounded by exp/log
    if (!v.empty()) v.front() = a;
    if (n > 1) v.back() = b;
    return v;
}

SweepAxis parseSweepAxis(const std::string& text) {
    const auto [key, spec] = splitKeyValue(text, "--param");
    SweepAxis axis;
    axis.spec = findParam(key);
    if (axis.spec == nullptr)
        throw badAxis(text, "unknown parameter '" + key + "' (heavelab-cli params lists them)");
    if (spec.find(':') != std::string::npos) {
        const auto parts = split(spec, ':');
        double a = 0, b = 0;
        long n = 0;
        if ((parts.size() != 3 && parts.size() != 4) || !parseDouble(trim(parts[0]), a) ||
            !parseDouble(trim(parts[1]), b) || !parseLong(trim(parts[2]), n) ||
            (parts.size() == 4 && trim(parts[3]) != "log" && trim(parts[3]) != "lin"))
            throw badAxis(text, "expected a:b:n, a:b:n:log or v1,v2,...");
        if (n < 1)
            throw badAxis(text, "the number of values n must be at least 1");
        if (static_cast<std::size_t>(n) > kMaxCases)
            throw badAxis(text, "the number of values n must be at most " +
                                    std::to_string(kMaxCases));
        const bool log = parts.size() == 4 && trim(parts[3]) == "log";
        if (log && (a <= 0 || b <= 0))
            throw badAxis(text, "log spacing needs positive end points");
        for (double v : spacedValues(a, b, n, log)) axis.values.push_back(formatNumber(v));
        return axis;
    }
    for (const auto& part : split(spec, ',')) {
        const auto v = trim(part);
        if (v.empty()) throw badAxis(text, "empty value in the list");
        axis.values.push_back(v);
    }
    return axis;
}

std::size_t caseCount(const std::vector<SweepAxis>& axes) {
    std::size_t n = axes.empty() ? 0 : 1;
    for (const auto& a : axes) {
        if (a.values.empty() || n > kMaxCases / a.values.size())
            throw CliError(ExitCode::kBadInput, "the sweep has more than " +
                                                    std::to_string(kMaxCases) + " cases");
        n *= a.values.size();
    }
    return n;
}

std::vector<std::size_t> caseCoordinates(const std::vector<SweepAxis>& axes, std::size_t index) {
    std::vector<std::size_t> c(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {
        c[k] = index % axes[k].values.size();
        index /= axes[k].values.size();
    }
    return c;
}

Shard parseShard(const std::string& text) {
    const auto slash = text.find('/');
    Shard s;
    if (slash == std::string::npos || !parseLong(text.substr(0, slash), s.index) ||
        !parseLong(text.substr(slash + 1), s.count) || s.count < 1 || s.index < 1 ||
        s.index > s.count)
        throw CliError(ExitCode::kBadInput,
                       "--shard '" + text + "': expected i/N with whole numbers 1 <= i <= N");
    return s;
}

CaseRange shardRange(std::size_t total, Shard shard) {
    // floor(total * i / N) in 128 bits: exact for every valid i/N (total * i overflowed 64 bits
    // for large i and dropped or duplicated cases)
    __extension__ typedef unsigned __int128 Wide;  // GCC and Clang; __extension__: -Wpedantic
    const auto i = static_cast<Wide>(shard.index);
    const auto n = static_cast<Wide>(shard.count);
    const auto t = static_cast<Wide>(total);
    return {static_cast<std::size_t>(t * (i - 1) / n), static_cast<std::size_t>(t * i / n)};
}

}  // namespace heavelab::cli
