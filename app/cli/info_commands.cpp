#include "info_commands.h"

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "model/analysis/modal.h"
#include "model/physics/params.h"
#include "markdown_table.h"
#include "text_table.h"

namespace heavelab::cli {
namespace {

using Json = nlohmann::ordered_json;

constexpr double kPi = 3.14159265358979323846;

// ---- presets

void listPresets(bool json, bool markdown) {
    if (markdown) {
        MarkdownTable t({"id", "title", "description"});
        for (const auto& s : presets()) t.addRow({markdownCode(s.id), s.title, s.description});
        t.print(std::cout);
        return;
    }
    if (json) {
        Json arr = Json::array();
        for (const auto& s : presets())
            arr.push_back({{"id", s.id}, {"title", s.title}, {"description", s.description}});
        std::cout << arr.dump(2) << '\n';
        return;
    }
    TextTable t({"id", "title"});
    for (const auto& s : presets()) t.addRow({s.id, s.title});
    t.print(std::cout);
}

// ---- params

std::string kindName(ParamKind k) {
    switch (k) {
        case ParamKind::kReal: return "real";
        case ParamKind::kInt: return "int";
        case ParamKind::kBool: return "bool";
        case ParamKind::kChoice: return "choice";
    }
    return "?";
}

std::string boundText(double v) {
    if (v >= 1e300) return "inf";
    if (v <= -1e300) return "-inf";
    return formatNumber(v);
}

std::string choicesText(const ParamSpec& s, const char* sep) {
    std::string out;
    for (auto c : paramChoices(s.id)) out += (out.empty() ? "" : sep) + std::string(c);
    return out;
}

std::string defaultText(const ParamSpec& s) {
    if (s.derivable) return "derived";
    if (s.kind == ParamKind::kChoice)
        return std::string(paramChoices(s.id)[static_cast<std::size_t>(s.def)]);
    return formatNumber(s.def);
}

std::string rangeText(const ParamSpec& s) {
    if (s.kind == ParamKind::kBool) return "0/1 (false/true)";
    if (s.kind == ParamKind::kChoice) return choicesText(s, " | ");
    return "[" + boundText(s.min) + ", " + boundText(s.max) + "]";
}

std::string description(const ParamSpec& s) {
    return s.doc.empty() ? std::string(s.label) : std::string(s.doc);
}

Json paramsJson() {
    Json arr = Json::array();
    for (const auto& s : paramTable()) {
        Json j;
        j["key"] = s.key;
        j["unit"] = s.unit;
        j["label"] = s.label;
        j["description"] = description(s);
        j["section"] = groupName(s.group);
        j["kind"] = kindName(s.kind);
        if (s.derivable)
            j["default"] = nullptr;  // derived by the static balance unless set
        else if (s.kind == ParamKind::kChoice)
            j["default"] = defaultText(s);
        else
            j["default"] = s.def;
        if (s.kind == ParamKind::kChoice) {
            Json c = Json::array();
            for (auto name : paramChoices(s.id)) c.push_back(name);
            j["choices"] = c;
        } else {
            // JSON has no infinity; an open bound is null
            j["min"] = s.min <= -1e300 ? Json(nullptr) : Json(s.min);
            j["max"] = s.max >= 1e300 ? Json(nullptr) : Json(s.max);
        }
        j["scale"] = s.scale == SliderScale::kLog ? "log" : "linear";
        j["derivable"] = s.derivable;
        arr.push_back(std::move(j));
    }
    return arr;
}

void printParamsMarkdown(std::ostream& out) {
    MarkdownTable t({"key", "unit", "default", "allowed range", "section", "description"});
    for (const auto& s : paramTable())
        t.addRow({markdownCode(s.key), markdownCode(s.unit), defaultText(s), rangeText(s),
                  std::string(groupName(s.group)), description(s)});
    t.print(out);
}

void listParams(bool json, bool markdown) {
    if (json) {
        std::cout << paramsJson().dump(2) << '\n';
        return;
    }
    if (markdown) {
        printParamsMarkdown(std::cout);
        return;
    }
    TextTable t({"key", "unit", "default", "range", "description"});
    for (const auto& s : paramTable())
        t.addRow({std::string(s.key), std::string(s.unit), defaultText(s), rangeText(s),
                  description(s)});
    t.print(std::cout);
}

// ---- modes

std::string fixed(double v, const char* fmt) {
    char buf[64];
    std::snprintf(buf, sizeof buf, fmt, v);
    return buf;
}

void printModes(const Scenario& sc, bool json) {
    const ModalResult r = calcModes(sc.params);
    const bool sub = sc.params.flag(P::sub_on);
    if (json) {
        Json j;
        j["id"] = sc.id;
        j["title"] = sc.title;
        j["dofs"] = r.dofNames;
        Json modes = Json::array();
        for (const auto& m : r.modes)
            modes.push_back({{"freq_hz", m.freqHz}, {"damping", m.damping}, {"shape", m.shape}});
        j["modes"] = modes;
        j["sub_on"] = sub;
        if (sub) {
            j["omega_bs_rad_s"] = r.omegaBs;
            j["f_bs_hz"] = r.omegaBs / (2 * kPi);
        }
        std::cout << j.dump(2) << '\n';
        return;
    }
    std::cout << "Linearised modes of " << (sc.title.empty() ? sc.id : sc.title)
              << " (shape = displacement, max |.| = 1)\n";
    std::vector<std::string> header{"mode", "f_n [Hz]", "zeta"};
    header.insert(header.end(), r.dofNames.begin(), r.dofNames.end());
    TextTable t(header);
    for (std::size_t i = 0; i < r.modes.size(); ++i) {
        const auto& m = r.modes[i];
        std::vector<std::string> row{std::to_string(i + 1), fixed(m.freqHz, "%.4f"),
                                     fixed(m.damping, "%.4f")};
        for (double v : m.shape) row.push_back(fixed(v, "%+.4f"));
        t.addRow(std::move(row));
    }
    t.print(std::cout);
    if (sub)
        std::cout << "impedance sub local frequency, eq. (10): omega_bs = sqrt((k_bs + k6)/m_bs) = "
                  << fixed(r.omegaBs, "%.4f") << " rad/s (" << fixed(r.omegaBs / (2 * kPi), "%.4f")
                  << " Hz)\n";
}

}  // namespace

Command addPresetsCommand(CLI::App& app) {
    auto json = std::make_shared<bool>(false);
    auto markdown = std::make_shared<bool>(false);
    auto* sub = app.add_subcommand("presets", "List the scenario presets (id, title)");
    auto* jsonFlag = sub->add_flag("--json", *json, "Machine-readable output (id, title, description)");
    sub->add_flag("--markdown", *markdown, "Markdown table (for docs/parameters.md)")
        ->excludes(jsonFlag);
    return {sub, [json, markdown] { listPresets(*json, *markdown); }};
}

Command addParamsCommand(CLI::App& app) {
    auto json = std::make_shared<bool>(false);
    auto markdown = std::make_shared<bool>(false);
    auto* sub = app.add_subcommand(
        "params", "List every parameter: key, unit, default, allowed range, description");
    auto* jsonFlag = sub->add_flag("--json", *json, "Machine-readable output");
    sub->add_flag("--markdown", *markdown, "Markdown table (for docs/parameters.md)")
        ->excludes(jsonFlag);
    return {sub, [json, markdown] { listParams(*json, *markdown); }};
}

Command addModesCommand(CLI::App& app) {
    struct Opts {
        ScenarioOptions source;
        bool json = false;
    };
    auto opts = std::make_shared<Opts>();
    auto* sub = app.add_subcommand(
        "modes", "Linearised modal analysis: f_n, zeta and mode shapes");
    addScenarioOptions(*sub, opts->source, false);
    sub->add_flag("--json", opts->json, "Machine-readable output");
    return {sub, [opts] { printModes(resolveScenario(opts->source), opts->json); }};
}

}  // namespace heavelab::cli
