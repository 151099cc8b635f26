// Operability study: case list, seeds, criterion, checks, run and cell summary; conventions and
// the summary's formulas in operability.h.
#include "model/study/operability.h"

#include <algorithm>
#include <cmath>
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
    const std::size_t cell = fromScatter() ? runCells[index / n] : index / n;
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
    if (fromScatter()) {  // absent otherwise, so a grid study keeps its id
        j["scatter"] = scatterName;
        j["probability"] = probability;
        j["run_cells"] = runCells;
        j["min_probability"] = minProbability;
    }
    return j.dump();
}

double OperabilityStudy::cellProbability(double h, double t) const {
    if (!fromScatter()) return 1.0 / static_cast<double>(gridCells());
    const auto i = static_cast<std::size_t>(std::find(hs.begin(), hs.end(), h) - hs.begin());
    const auto k = static_cast<std::size_t>(std::find(tp.begin(), tp.end(), t) - tp.begin());
    return i < hs.size() && k < tp.size() ? probability[i * tp.size() + k] : 0.0;
}

std::string OperabilityStudy::id() const {
    return fnv1a64Hex(definitionLine());
}

std::vector<std::string> OperabilityStudy::metricColumns() const {
    return metricNames(base.flag(P::sub_on));
}

namespace {

// The grid of a scatter diagram: its Hs rows and Tp columns (Tz converted with the scenario's
// gamma), p per cell, the cells with p > 0 and p >= minP to run. Cells are checked against the
// ranges of Hs and Tp only where they run.
void setScatterGrid(OperabilityStudy& st, const ScatterDiagram& d, double minP,
                    const OperabilityFields& f) {
    if (!(minP >= 0 && minP < 1))
        throw std::invalid_argument(f.minProbability + " " + formatValue(minP) +
                                    ": must be in [0, 1)");
    st.hs = d.hs;
    st.tp.clear();
    for (double period : d.periods)
        st.tp.push_back(d.period == ScatterPeriod::kTz ? tpFromTz(period, st.base[P::gamma]) : period);
    if (d.period == ScatterPeriod::kTz) st.tz = d.periods;
    st.scatterName = d.name;
    st.minProbability = minP;
    st.probability.resize(st.gridCells());
    for (std::size_t i = 0; i < d.hs.size(); ++i)
        for (std::size_t k = 0; k < d.periods.size(); ++k) {
            const std::size_t cell = i * d.periods.size() + k;
            st.probability[cell] = d.probability(i, k);
            if (st.probability[cell] <= 0 || st.probability[cell] < minP) continue;
            st.runCells.push_back(cell);
            auto check = [&](const ParamSpec& spec, double v, const char* what) {
                if (v < spec.min || v > spec.max)
                    throw std::invalid_argument(
                        d.name + ": cell Hs " + formatValue(d.hs[i]) + " m, " + d.periodName() +
                        " " + formatValue(d.periods[k]) + " s (p = " +
                        formatValue(st.probability[cell]) + "): " + what + " " + formatValue(v) +
                        " outside [" + formatValue(spec.min) + ", " + formatValue(spec.max) + "]");
            };
            check(paramSpec(P::Hs), st.hs[i], "Hs");
            check(paramSpec(P::Tp), st.tp[k], "Tp");
        }
}

}  // namespace

OperabilityStudy makeOperabilityStudy(const Params& base, const std::vector<ScenarioEvent>& events,
                                      const OperabilityRequest& rq, const OperabilityFields& f) {
    OperabilityStudy study;
    study.base = base;
    study.base.set(P::heave_type, static_cast<double>(HeaveType::kJonswap));
    study.events = events;
    if (rq.duration < 0 || !std::isfinite(rq.duration))
        throw std::invalid_argument(f.duration + " " + formatValue(rq.duration) +
                                    ": must be > 0 s (the length of a sea state)");
    if (rq.duration > 0) {
        const double tEnd = study.base[P::t_win0] + rq.duration;
        const ParamSpec& te = paramSpec(P::t_end);
        if (tEnd > te.max)
            throw std::invalid_argument(f.duration + " " + formatValue(rq.duration) +
                                        ": t_win0 + duration must be at most t_end's " +
                                        formatValue(te.max) + " s");
        study.base.set(P::t_end, tEnd);
    }
    if (rq.scatter != nullptr) {
        setScatterGrid(study, *rq.scatter, rq.minProbability, f);
    } else {
        study.hs = parseNumberAxis(rq.hs, f.hs, paramSpec(P::Hs));
        study.tp = parseNumberAxis(rq.tp, f.tp, paramSpec(P::Tp));
    }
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
    for (std::size_t k = 0; k < study.cellCount(); ++k) {
        const StudyCase c = study.at(k * static_cast<std::size_t>(study.seeds));
        study.paramsFor(c).validate();
    }
    if (study.caseCount() == 0)
        throw std::invalid_argument(f.minProbability + " " + formatValue(rq.minProbability) +
                                    ": no cell of the scatter diagram is left to run");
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
        double sum = 0, worst = 0, lo = 0, hi = 0;
        std::size_t ok = 0, j = i;
        for (; j < cases.size() && cases[j].hs == cell.hs && cases[j].tp == cell.tp; ++j) {
            if (!cases[j].kpi) {
                ++cell.failedRuns;
                continue;
            }
            const double v = *cases[j].kpi;
            cell.passingSeeds += c.passes(v) ? 1 : 0;
            lo = ok == 0 ? v : std::min(lo, v);
            hi = ok == 0 ? v : std::max(hi, v);
            worst = ok == 0 ? v : (c.atMost ? std::max(worst, v) : std::min(worst, v));
            sum += v;
            ++ok;
        }
        cell.seeds = j - i;
        if (ok > 0) {
            cell.mean = sum / static_cast<double>(ok);
            cell.worst = worst;
            cell.margin = c.margin(worst);
            cell.spread = hi - lo;
        }
        cell.pass = cell.failedRuns == 0 && ok > 0 && c.passes(worst);
        cells.push_back(cell);
        i = j;
    }
    return cells;
}

}  // namespace heavelab::study
