#include "freq_command.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "model/analysis/frequency_response.h"
#include "model/analysis/linear_model.h"
#include "model/study/axis.h"
#include "text_table.h"

namespace heavelab::cli {
namespace {

struct FreqOptions {
    ScenarioOptions source;
    std::string input = "heave";
    std::optional<std::string> freqs;  // given (even as ""): parsed, never the default
    bool json = false;
    std::string csvFile;
};

const std::string kRangeText = "(0, 1000] Hz";

CliError badFreq(const std::string& text, const std::string& why) {
    return CliError(ExitCode::kBadInput, "--f '" + text + "': " + why);
}

std::string trim(const std::string& s) {
    const auto b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return {};
    return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    for (;;) {
        const auto pos = s.find(sep, start);
        parts.push_back(trim(s.substr(start, pos - start)));
        if (pos == std::string::npos) return parts;
        start = pos + 1;
    }
}

template <class T>
bool parseNumber(const std::string& s, T& v) {
    const char* e = s.data() + s.size();
    const auto r = std::from_chars(s.data(), e, v);
    return !s.empty() && r.ec == std::errc() && r.ptr == e;
}

double checkedFrequency(const std::string& all, const std::string& item) {
    double f = 0;
    if (!parseNumber(item, f) || !std::isfinite(f))
        throw badFreq(all,
                      "'" + item + "' is not a number (expected f1,f2,... or a:b:n[:log] in Hz)");
    if (!(f > 0.0) || f > kFreqMaxHz)
        throw badFreq(
            all, "frequency " + formatNumber(f) + " Hz is outside the allowed range " + kRangeText);
    return f;
}

std::string unitPer(const Channel& out, const Channel& in) {
    return out.unit + "/" + in.unit;
}

void printTable(const FrequencyResponse& r, const LinearModel& m, const Scenario& sc) {
    std::printf("Small-signal frequency response of %s, input %s [%s] (%s)\n",
                (sc.title.empty() ? sc.id : sc.title).c_str(), r.input.name.c_str(),
                r.input.unit.c_str(), r.input.description.c_str());
    std::printf(
        "linearised at the balanced equilibrium, contact closed; describing functions at "
        "w_d = %.4g rad/s, X = %.4g m: seal c1_eff = %.6g N s/m, dolly %.6g N s/m, "
        "pump c_eq = %.4g 1/s\n",
        m.omegaD, m.amplitude, m.sealDamping, m.dollyDamping, m.pumpDamping);
    std::vector<std::string> header{"f [Hz]"};
    for (const auto& o : r.outputs) {
        header.push_back("|" + o.output.name + "| [" + unitPer(o.output, r.input) + "]");
        header.push_back("phase [deg]");
    }
    TextTable t(header);
    char buf[64];
    for (std::size_t k = 0; k < r.freqHz.size(); ++k) {
        std::vector<std::string> row;
        std::snprintf(buf, sizeof buf, "%.5g", r.freqHz[k]);
        row.emplace_back(buf);
        for (const auto& o : r.outputs) {
            std::snprintf(buf, sizeof buf, "%.5g", o.mag[k]);
            row.emplace_back(buf);
            std::snprintf(buf, sizeof buf, "%.2f", o.phaseDeg[k]);
            row.emplace_back(buf);
        }
        t.addRow(std::move(row));
    }
    t.print(std::cout);
}

std::string toJson(const FrequencyResponse& r) {
    nlohmann::ordered_json j;
    j["input"] = r.input.name;
    j["f_Hz"] = r.freqHz;
    auto outs = nlohmann::ordered_json::object();
    for (const auto& o : r.outputs) {
        nlohmann::ordered_json e;
        e["mag"] = o.mag;
        e["phase_deg"] = o.phaseDeg;
        outs[o.output.name] = std::move(e);
    }
    j["outputs"] = std::move(outs);
    return j.dump(2) + "\n";
}

void writeCsv(std::ostream& out, const FrequencyResponse& r) {
    out << "f [Hz]";
    for (const auto& o : r.outputs)
        out << ',' << csvField(o.output.name + "_mag [" + unitPer(o.output, r.input) + "]") << ','
            << csvField(o.output.name + "_phase [deg]");
    out << '\n';
    for (std::size_t k = 0; k < r.freqHz.size(); ++k) {
        out << formatNumber(r.freqHz[k]);
        for (const auto& o : r.outputs)
            out << ',' << formatNumber(o.mag[k]) << ',' << formatNumber(o.phaseDeg[k]);
        out << '\n';
    }
}

void execute(const FreqOptions& o) {
    if (o.input != "heave" && o.input != "seal_force")
        throw CliError(ExitCode::kBadInput,
                       "--input '" + o.input + "' is not an input; allowed: heave, seal_force");
    checkDistinctPaths({{"--scenario", o.source.scenarioFile, false}, {"--csv", o.csvFile, true}});
    const std::vector<double> f =
        o.freqs ? parseFrequencies(*o.freqs)
                : logFrequencyGrid(kDefaultFreqMinHz, kDefaultFreqMaxHz, kDefaultFreqCount);
    const Scenario sc = resolveScenario(o.source);
    LinearModel m;
    try {
        m = buildLinearModel(sc.params);
    } catch (const std::invalid_argument& e) {  // includes BalanceError
        throw CliError(ExitCode::kBadInput, e.what());
    }
    // an unwritable path fails before any work (there is little work, but the habit holds)
    std::unique_ptr<OutputFile> csv = openOutput(o.csvFile);
    const FrequencyResponse r = frequencyResponse(m, o.input, f);
    if (csv) {
        writeCsv(csv->stream(), r);
        commitOutput(*csv);
        return;
    }
    if (o.json)
        std::cout << toJson(r);
    else
        printTable(r, m, sc);
    std::cout << std::flush;
    if (!std::cout) throw CliError(ExitCode::kIo, "cannot write the response to stdout");
}

}  // namespace

std::vector<double> parseFrequencies(const std::string& text) {
    const std::string spec = trim(text);
    if (spec.empty()) throw badFreq(text, "no frequency given; expected a:b:n, a:b:n:log or f1,f2,... (Hz)");
    if (spec.find(':') != std::string::npos) {
        const auto parts = split(spec, ':');
        long n = 0;
        if ((parts.size() != 3 && parts.size() != 4) || !parseNumber(parts[2], n) ||
            (parts.size() == 4 && parts[3] != "log" && parts[3] != "lin"))
            throw badFreq(text, "expected a:b:n, a:b:n:log or f1,f2,... (Hz)");
        const double a = checkedFrequency(text, parts[0]);
        const double b = checkedFrequency(text, parts[1]);
        if (n < 1 || n > kFreqMaxCount)
            throw badFreq(text, "the number of frequencies n = " + parts[2] +
                                    " is outside the allowed range [1, " +
                                    std::to_string(kFreqMaxCount) + "]");
        return study::spacedValues(a, b, n, parts.size() == 4 && parts[3] == "log");
    }
    std::vector<double> f;
    for (const auto& item : split(spec, ',')) {
        if (item.empty()) throw badFreq(text, "empty value in the list");
        f.push_back(checkedFrequency(text, item));
    }
    if (static_cast<long>(f.size()) > kFreqMaxCount)
        throw badFreq(text, "more than " + std::to_string(kFreqMaxCount) + " frequencies");
    return f;
}

Command addFreqCommand(CLI::App& app) {
    auto opts = std::make_shared<FreqOptions>();
    auto* sub = app.add_subcommand(
        "freq",
        "Frequency response of the small-signal model: |H| and phase from "
        "heave or seal force to bit load, rope load, stroke, ...");
    addScenarioOptions(*sub, opts->source, false);
    sub->add_option("--input", opts->input,
                    "heave (vessel heave, per m) or seal_force (force on the compensator, per N); "
                    "default heave")
        ->type_name("NAME");
    sub->add_option("--f", opts->freqs,
                    "Frequencies in Hz: f1,f2,... or a:b:n (linear) or a:b:n:log; default "
                    "0.02:20:400:log; allowed range " +
                        kRangeText)
        ->type_name("LIST|GRID");
    auto* json = sub->add_flag("--json", opts->json,
                               "JSON {\"input\", \"f_Hz\", \"outputs\": {name: {mag, phase_deg}}}");
    sub->add_option("--csv", opts->csvFile, "Write a CSV table (f, then mag and phase per output)")
        ->type_name("FILE")
        ->excludes(json);
    sub->footer(
        "Magnitudes in SI output units per SI input unit (N/m, m/m per metre of heave; N/N, m/N "
        "per newton of seal force); phase in degrees in (-180, 180].\n"
        "Example: heavelab-cli freq --preset I1 --f 0.1,1.9,4.3 --json");
    return {sub, [opts] { execute(*opts); }};
}

}  // namespace heavelab::cli
