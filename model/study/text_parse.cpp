// Whole-text parsing helpers of model/study (no equations).
#include "model/study/text_parse.h"

#include <charconv>
#include <cmath>

namespace heavelab::study::detail {

std::optional<double> parseFiniteDouble(const std::string& t) {
    double v = 0;
    const char* e = t.data() + t.size();
    const auto r = std::from_chars(t.data(), e, v);
    if (t.empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<long> parseWholeLong(const std::string& t) {
    long v = 0;
    const char* e = t.data() + t.size();
    const auto r = std::from_chars(t.data(), e, v);
    if (t.empty() || r.ec != std::errc() || r.ptr != e) return std::nullopt;
    return v;
}

std::vector<std::string> split(const std::string& text, char sep) {
    std::vector<std::string> out;
    std::size_t start = 0;
    for (;;) {
        const auto pos = text.find(sep, start);
        out.push_back(
            text.substr(start, pos == std::string::npos ? std::string::npos : pos - start));
        if (pos == std::string::npos) return out;
        start = pos + 1;
    }
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return {};
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

}  // namespace heavelab::study::detail
