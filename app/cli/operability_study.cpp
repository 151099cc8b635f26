// Case list, seeds, shards, criterion, CSV header and cell summary of an operability study; the
// conventions are in operability_study.h.
#include "operability_study.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "cli_common.h"
#include "model/metrics.h"
#include "model/scenario.h"
#include "text_table.h"

namespace heavelab::cli {
namespace {

using Json = nlohmann::ordered_json;

std::optional<double> parseDouble(const std::string& t) {
    double v = 0;
    const char* e = t.data() + t.size();
    const auto r = std::from_chars(t.data(), e, v);
    if (t.empty() || r.ec != std::errc() || r.ptr != e || !std::isfinite(v)) return std::nullopt;
    return v;
}

std::optional<long> parseLong(const std::string& t) {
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

// Largest number of values one axis may have: a study of 10^4 x 10^4 cells is already far beyond
// one machine; the bound keeps the case count inside size_t with room to spare.
constexpr long kMaxAxisValues = 10000;

}  // namespace

std::string Criterion::text() const {
    return kpi + (atMost ? "<=" : ">=") + formatNumber(value);
}

Criterion parseCriterion(const std::string& text, const std::vector<std::string>& kpis) {
    std::string names;
    for (const auto& k : kpis) names += (names.empty() ? "" : ", ") + k;
    auto bad = [&](const std::string& why) {
        return CliError(ExitCode::kBadInput, "--criterion '" + text + "': " + why);
    };
    Criterion c;
    auto pos = text.find("<=");
    c.atMost = true;
    if (pos == std::string::npos) {
        pos = text.find(">=");
        c.atMost = false;
    }
    if (pos == std::string::npos) throw bad("expected KPI<=VALUE or KPI>=VALUE");
    c.kpi = text.substr(0, pos);
    bool known = false;
    for (const auto& k : kpis) known = known || k == c.kpi;
    if (!known) throw bad("unknown KPI '" + c.kpi + "' (allowed: " + names + ")");
    const auto v = parseDouble(text.substr(pos + 2));
    if (!v) throw bad("'" + text.substr(pos + 2) + "' is not a finite number");
    c.value = *v;
    return c;
}

std::vector<double> parseStudyAxis(const std::string& text, const std::string& flag,
                                   const ParamSpec& spec) {
    const std::string range = "[" + formatNumber(spec.min) + ", " + formatNumber(spec.max) + "] " +
                              std::string(spec.unit);
    auto bad = [&](const std::string& why) {
        return CliError(ExitCode::kBadInput, flag + " '" + text + "': " + why);
    };
    std::vector<double> values;
    const auto colon = split(text, ':');
    if (colon.size() == 3) {
        const auto a = parseDouble(colon[0]);
        const auto b = parseDouble(colon[1]);
        const auto n = parseLong(colon[2]);
        if (!a || !b) throw bad("expected a:b:n with numbers a, b (allowed range " + range + ")");
        if (!n || *n < 1 || *n > kMaxAxisValues)
            throw bad("n must be a whole number in [1, " + std::to_string(kMaxAxisValues) + "]");
        if (*n == 1 && *a != *b) throw bad("n = 1 needs a = b");
        for (long i = 0; i < *n; ++i)
            values.push_back(i == *n - 1 ? *b
                                         : *a + (*b - *a) * static_cast<double>(i) /
                                                    static_cast<double>(*n - 1));
    } else if (colon.size() == 1) {
        for (const auto& item : split(text, ',')) {
            const auto v = parseDouble(item);
            if (!v) throw bad("'" + item + "' is not a number (expected a:b:n or v1,v2,...)");
            values.push_back(*v);
        }
        if (static_cast<long>(values.size()) > kMaxAxisValues)
            throw bad("at most " + std::to_string(kMaxAxisValues) + " values");
    } else {
        throw bad("expected a:b:n or v1,v2,...");
    }
    for (double v : values)
        if (!(v >= spec.min && v <= spec.max))
            throw bad("value " + formatNumber(v) + " is outside the allowed range " + range);
    return values;
}

StudyShard parseStudyShard(const std::string& text) {
    const auto parts = split(text, '/');
    const auto i = parts.size() == 2 ? parseLong(parts[0]) : std::nullopt;
    const auto n = parts.size() == 2 ? parseLong(parts[1]) : std::nullopt;
    if (!i || !n || *n < 1 || *n > 1000000 || *i < 1 || *i > *n)
        throw CliError(ExitCode::kBadInput,
                       "--shard '" + text + "': expected i/N with 1 <= i <= N <= 1000000");
    return {*i, *n};
}

CaseBlock shardBlock(std::size_t total, StudyShard s) {
    const auto count = static_cast<std::size_t>(s.count);
    const auto i = static_cast<std::size_t>(s.index);
    // total * i fits easily: total <= 10^4 * 10^4 * 10^6 = 10^14, count <= 10^6
    return {total * (i - 1) / count, total * i / count};
}

StudyCase Study::at(std::size_t index) const {
    const auto n = static_cast<std::size_t>(seeds);
    StudyCase c;
    c.index = index;
    c.seed = baseSeed() + index % n;
    const std::size_t cell = index / n;
    c.tp = tp[cell % tp.size()];
    c.hs = hs[cell / tp.size()];
    return c;
}

Params Study::paramsFor(const StudyCase& c) const {
    Params p = base;
    p.set(P::Hs, c.hs);
    p.set(P::Tp, c.tp);
    p.set(P::seed, static_cast<double>(c.seed));
    return p;
}

std::string Study::definitionLine() const {
    Scenario sc;  // parameters only: id, title and description do not change the study
    sc.params = base;
    Json j;
    j["scenario"] = Json::parse(scenarioToJson(sc));
    j["hs_m"] = hs;
    j["tp_s"] = tp;
    j["seeds"] = seeds;
    j["base_seed"] = baseSeed();
    j["criterion"] = criterion.text();
    j["case_order"] = "hs outer, tp, seed inner; seed = base_seed + j";
    return j.dump();
}

std::string fnv1a64Hex(const std::string& text) {
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (unsigned char ch : text) {
        h ^= ch;
        h *= 0x100000001b3ULL;
    }
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
    return buf;
}

std::string Study::id() const {
    return fnv1a64Hex(definitionLine());
}

std::vector<std::string> Study::metricColumns() const {
    return metricNames(base.flag(P::sub_on));
}

std::string studyCsvHeader(const Study& s, StudyShard shard, CaseBlock block) {
    const std::string def = s.definitionLine();
    std::string h = std::string(kOperabilityMagic) + "\n";
    h += "# study: " + fnv1a64Hex(def) + "\n";
    h += "# definition: " + def + "\n";
    h += "# criterion: " + s.criterion.text() + "\n";
    h += "# shard: " + std::to_string(shard.index) + "/" + std::to_string(shard.count) +
         ", cases [" + std::to_string(block.begin) + ", " + std::to_string(block.end) + ") of " +
         std::to_string(s.caseCount()) + "\n";
    h += "case,hs_m,tp_s,seed";
    for (const auto& m : s.metricColumns()) h += "," + m;
    h += ",error\n";
    return h;
}

void printCellSummary(std::ostream& out, const std::vector<CaseKpi>& cases, const Criterion& c) {
    TextTable t({"Hs [m]", "Tp [s]", "seeds", c.kpi + " mean", c.kpi + " worst", c.text()});
    std::size_t i = 0;
    std::size_t pass = 0, cells = 0;
    while (i < cases.size()) {
        std::size_t j = i;
        double sum = 0, worst = 0;
        std::size_t ok = 0;
        bool failed = false;
        for (; j < cases.size() && cases[j].hs == cases[i].hs && cases[j].tp == cases[i].tp; ++j) {
            if (!cases[j].kpi) {
                failed = true;
                continue;
            }
            const double v = *cases[j].kpi;
            worst = ok == 0 ? v : (c.atMost ? std::max(worst, v) : std::min(worst, v));
            sum += v;
            ++ok;
        }
        char mean[32] = "-", w[32] = "-";
        if (ok > 0) {
            std::snprintf(mean, sizeof mean, "%.4g", sum / static_cast<double>(ok));
            std::snprintf(w, sizeof w, "%.4g", worst);
        }
        const bool passes = !failed && ok > 0 && c.passes(worst);
        pass += passes ? 1 : 0;
        ++cells;
        t.addRow({cases[i].hs, cases[i].tp, std::to_string(j - i), mean, w,
                  failed   ? "FAIL (run failed)"
                  : passes ? "PASS"
                           : "FAIL"});
        i = j;
    }
    t.print(out);
    out << pass << " of " << cells << " cells pass " << c.text() << " (worst over seeds)\n";
}

}  // namespace heavelab::cli
