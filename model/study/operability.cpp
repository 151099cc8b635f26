// Operability study: case list, seeds, criterion, checks, run and cell summary; conventions and
// the summary's formulas in operability.h.
#include "model/study/operability.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "model/study/axis.h"
#include "model/analysis/metrics.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"
#include "model/study/study_file.h"
#include "model/study/text_parse.h"

namespace heavelab::study {

using Json = nlohmann::ordered_json;

std::string Criterion::text() const {
    return kpi + (atMost ? "<=" : ">=") + formatValue(value);
}

Criterion parseCriterion(const std::string& text, const std::vector<std::string>& kpis,
                         const std::string& field) {
    std::string names;
    for (const auto& k : kpis) names += (names.empty() ? "" : ", ") + k;
    auto bad = [&](const std::string& why) {
        return std::invalid_argument(field + " '" + text + "': " + why);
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
    if (std::find(kpis.begin(), kpis.end(), c.kpi) == kpis.end())
        throw bad("unknown KPI '" + c.kpi + "' (allowed: " + names + ")");
    const auto v = detail::parseFiniteDouble(text.substr(pos + 2));
    if (!v) throw bad("'" + text.substr(pos + 2) + "' is not a finite number");
    c.value = *v;
    return c;
}

StudyCase OperabilityStudy::at(std::size_t index) const {
    const auto n = static_cast<std::size_t>(seeds);
    StudyCase c;
    c.index = index;
    c.seed = baseSeed() + index % n;
    const std::size_t cell = index / n;
    c.tp = tp[cell % tp.size()];
    c.hs = hs[cell / tp.size()];
    return c;
}

Params OperabilityStudy::paramsFor(const StudyCase& c) const {
    Params p = base;
    p.set(P::Hs, c.hs);
    p.set(P::Tp, c.tp);
    p.set(P::seed, static_cast<double>(c.seed));
    return p;
}

std::string OperabilityStudy::definitionLine() const {
    Scenario sc;  // parameters and events only: id, title and description do not change a case
    sc.params = base;
    sc.events = events;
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

std::string OperabilityStudy::id() const {
    return fnv1a64Hex(definitionLine());
}

std::vector<std::string> OperabilityStudy::metricColumns() const {
    return metricNames(base.flag(P::sub_on));
}

OperabilityStudy makeOperabilityStudy(const Params& base, const std::vector<ScenarioEvent>& events,
                                      const OperabilityRequest& rq, const OperabilityFields& f) {
    OperabilityStudy study;
    study.base = base;
    study.base.set(P::heave_type, static_cast<double>(HeaveType::kJonswap));
    study.events = events;
    study.hs = parseNumberAxis(rq.hs, f.hs, paramSpec(P::Hs));
    study.tp = parseNumberAxis(rq.tp, f.tp, paramSpec(P::Tp));
    if (rq.seeds < 1 || rq.seeds > kMaxSeeds)
        throw std::invalid_argument(f.seeds + " " + std::to_string(rq.seeds) + ": must be in [1, " +
                                    std::to_string(kMaxSeeds) + "]");
    study.seeds = rq.seeds;
    const double lastSeed = study.base[P::seed] + static_cast<double>(rq.seeds - 1);
    if (lastSeed > paramSpec(P::seed).max)
        throw std::invalid_argument(f.seeds + " " + std::to_string(rq.seeds) +
                                    ": seed + N - 1 exceeds the largest seed " +
                                    formatValue(paramSpec(P::seed).max));
    study.criterion = parseCriterion(rq.criterion, study.metricColumns(), f.criterion);
    const std::size_t total = study.caseCount();
    if (total > kMaxStudyCases)
        throw std::invalid_argument(f.hs + " x " + f.tp + " x " + f.seeds + " gives " +
                                    std::to_string(total) + " cases; at most " +
                                    std::to_string(kMaxStudyCases));
    // every parameter set is checked before any case runs; the static balance does not depend
    // on the sea, so one probe Simulation checks it for all
    for (double h : study.hs)
        for (double t : study.tp) study.paramsFor({0, h, t, study.baseSeed()}).validate();
    if (!events.empty()) validateEvents(study.paramsFor(study.at(0)), events);
    Simulation probe(study.paramsFor(study.at(0)));
    return study;
}

std::vector<OperabilityCaseResult> runOperability(
    const OperabilityStudy& study, const RunControl& control, CaseRange range,
    const std::function<void(const OperabilityCaseResult&)>& onResult, RunSummary* summary) {
    const std::size_t n = range.size();
    std::vector<std::optional<OperabilityCaseResult>> slots(n);
    std::vector<OperabilityCaseResult> out;
    out.reserve(n);
    const RunSummary s = runCases(
        n, control,
        [&](std::size_t i) {
            const StudyCase c = study.at(range.begin + i);
            slots[i] = OperabilityCaseResult{c, runCase(study.paramsFor(c), study.events)};
        },
        [&](std::size_t i) {
            out.push_back(std::move(*slots[i]));
            slots[i].reset();
            if (onResult) onResult(out.back());
        });
    if (summary != nullptr) *summary = s;
    return out;
}

std::vector<CaseKpi> caseKpis(const std::vector<OperabilityCaseResult>& results,
                              const Criterion& criterion) {
    std::vector<CaseKpi> k;
    k.reserve(results.size());
    for (const auto& r : results) {
        CaseKpi c{r.c.hs, r.c.tp, std::nullopt};
        if (r.result.ok()) c.kpi = metricValue(r.result.metrics, criterion.kpi);
        k.push_back(c);
    }
    return k;
}

std::vector<CellSummary> summariseCells(const std::vector<CaseKpi>& cases, const Criterion& c) {
    std::vector<CellSummary> cells;
    std::size_t i = 0;
    while (i < cases.size()) {
        CellSummary cell;
        cell.hs = cases[i].hs;
        cell.tp = cases[i].tp;
        double sum = 0, worst = 0;
        std::size_t ok = 0, j = i;
        for (; j < cases.size() && cases[j].hs == cell.hs && cases[j].tp == cell.tp; ++j) {
            if (!cases[j].kpi) {
                ++cell.failedRuns;
                continue;
            }
            const double v = *cases[j].kpi;
            worst = ok == 0 ? v : (c.atMost ? std::max(worst, v) : std::min(worst, v));
            sum += v;
            ++ok;
        }
        cell.seeds = j - i;
        if (ok > 0) {
            cell.mean = sum / static_cast<double>(ok);
            cell.worst = worst;
            cell.margin = c.margin(worst);
        }
        cell.pass = cell.failedRuns == 0 && ok > 0 && c.passes(worst);
        cells.push_back(cell);
        i = j;
    }
    return cells;
}

}  // namespace heavelab::study
