// Sweep grid, case parameters, identity and run; conventions in sweep.h.
#include "model/study/sweep.h"

#include <optional>
#include <set>
#include <stdexcept>
#include <string_view>

#include <nlohmann/json.hpp>

#include "model/io/scenario.h"
#include "model/study/study_file.h"

namespace heavelab::study {
namespace {

using Json = nlohmann::ordered_json;

std::string columnText(const Params& p, const ParamSpec& spec) {
    if (spec.kind == ParamKind::kChoice)
        return std::string(paramChoices(spec.id)[static_cast<std::size_t>(p[spec.id])]);
    return formatValue(p[spec.id]);
}

}  // namespace

std::size_t caseCount(const std::vector<SweepAxis>& axes) {
    std::size_t n = axes.empty() ? 0 : 1;
    for (const auto& a : axes) {
        if (a.size() == 0 || n > kMaxSweepCases / a.size())
            throw std::invalid_argument("the sweep has more than " +
                                        std::to_string(kMaxSweepCases) + " cases");
        n *= a.size();
    }
    return n;
}

std::vector<std::size_t> caseCoordinates(const std::vector<SweepAxis>& axes, std::size_t index) {
    std::vector<std::size_t> c(axes.size());
    for (std::size_t k = axes.size(); k-- > 0;) {
        c[k] = index % axes[k].size();
        index /= axes[k].size();
    }
    return c;
}

Params Sweep::paramsFor(std::size_t index) const {
    Params p = base;
    const auto c = coordinates(index);
    for (std::size_t k = 0; k < axes.size(); ++k)
        p.setFromString(axes[k].spec->key, axes[k].text(c[k]));
    return p;
}

std::string Sweep::label(std::size_t index) const {
    std::string s;
    const auto c = coordinates(index);
    for (std::size_t k = 0; k < axes.size(); ++k) {
        if (k != 0) s += ' ';
        s.append(axes[k].spec->key).append("=").append(axes[k].text(c[k]));
    }
    return s;
}

std::string Sweep::definitionLine() const {
    Scenario sc;  // parameters and events only: id, title and description do not change a case
    sc.params = base;
    sc.events = events;
    Json j;
    j["scenario"] = Json::parse(scenarioToJson(sc));
    // the axes' values are spliced into the dump one by one: a JSON array of 10^7 strings would
    // take gigabytes where their text takes ~100 MB
    Json ax = Json::array();
    for (const auto& a : axes)
        ax.push_back({{"key", std::string(a.spec->key)}, {"values", Json::array()}});
    j["axes"] = ax;
    j["case_order"] = "first axis outer, last axis inner";
    const std::string dumped = j.dump();
    const std::string empty = "\"values\":[]";
    std::string line;
    std::size_t from = dumped.find("\"axes\":[");
    line.append(dumped, 0, from);
    for (const auto& a : axes) {
        const std::size_t at = dumped.find(empty, from) + empty.size() - 1;
        line.append(dumped, from, at - from);
        // canonical text (3.6e5 and 360000 are the same case), as typed if refused
        Params p = base;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const std::string v = a.text(i);
            if (i != 0) line += ',';
            try {
                p.setFromString(a.spec->key, v);
                line += Json(columnText(p, *a.spec)).dump();
            } catch (const std::invalid_argument&) {
                line += Json(v).dump();
            }
        }
        from = at;
    }
    line.append(dumped, from);
    return line;
}

std::string Sweep::id() const {
    return fnv1a64Hex(definitionLine());
}

std::vector<std::string> Sweep::metricColumns() const {
    return metricNames(true);
}

void checkSweep(const Sweep& sweep, const std::string& field) {
    if (sweep.axes.empty()) throw std::invalid_argument(field + ": no parameter to sweep");
    if (sweep.axes.size() > kMaxSweepAxes)
        throw std::invalid_argument(field + ": at most two parameters can be swept");
    std::set<std::string_view> keys;
    for (const auto& a : sweep.axes) {
        if (a.spec == nullptr) throw std::invalid_argument(field + ": an axis has no parameter");
        if (!keys.insert(a.spec->key).second)
            throw std::invalid_argument(field + ": '" + std::string(a.spec->key) +
                                        "' is swept twice");
        checkAxisValues(a, sweep.base, field, std::string(a.spec->key));
    }
    (void)sweep.caseCount();  // throws above kMaxSweepCases
}

Sweep makeSweep(const Params& base, const std::vector<ScenarioEvent>& events,
                const std::vector<std::string>& axisTexts, const std::string& field) {
    if (axisTexts.size() > kMaxSweepAxes)
        throw std::invalid_argument(field + ": at most two parameters can be swept");
    Sweep s{base, events, {}};
    std::set<std::string_view> keys;
    for (const auto& text : axisTexts) {
        SweepAxis a = parseSweepAxis(text, field);
        if (!keys.insert(a.spec->key).second)
            throw std::invalid_argument(field + ": '" + std::string(a.spec->key) +
                                        "' is swept twice");
        // every value is range-checked now, so a typo fails before hours of runs
        checkAxisValues(a, base, field, text);
        s.axes.push_back(std::move(a));
    }
    (void)s.caseCount();
    return s;
}

SweepCaseResult runSweepCase(const Sweep& sweep, std::size_t index) {
    SweepCaseResult r;
    r.index = index;
    r.coordinates = sweep.coordinates(index);
    Params p = sweep.base;
    try {
        for (std::size_t k = 0; k < sweep.axes.size(); ++k) {
            const auto& a = sweep.axes[k];
            p.setFromString(a.spec->key, a.text(r.coordinates[k]));
            r.values.push_back(p[a.spec->id]);
            r.valueTexts.push_back(columnText(p, *a.spec));
        }
    } catch (const std::exception& e) {
        r.result.error = e.what();
        r.values.resize(sweep.axes.size(), 0.0);
        r.valueTexts.resize(sweep.axes.size());
        return r;
    }
    r.result = runCase(p, sweep.events);
    return r;
}

SweepRun runSweep(const Sweep& sweep, const RunControl& control, CaseRange range,
                  const std::function<void(const SweepCaseResult&)>& onResult) {
    SweepRun run;
    const std::size_t n = range.size();
    std::vector<std::optional<SweepCaseResult>> slots(n);
    run.cases.reserve(n);
    run.summary = runCases(
        n, control, [&](std::size_t i) { slots[i] = runSweepCase(sweep, range.begin + i); },
        [&](std::size_t i) {
            run.cases.push_back(std::move(*slots[i]));
            slots[i].reset();
            if (onResult) onResult(run.cases.back());
        });
    return run;
}

SweepRun runSweep(const Sweep& sweep, const RunControl& control) {
    return runSweep(sweep, control, {0, sweep.caseCount()});
}

}  // namespace heavelab::study
