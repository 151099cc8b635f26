#include "cli_common.h"

#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>

#if defined(_WIN32)
#include <io.h>
#else
#include <unistd.h>
#endif

#include "model/util/output_file.h"
#include "model/physics/heave.h"
#include "model/physics/params.h"
#include "model/run/events.h"
#include "model/util/text_limits.h"

namespace heavelab::cli {

void addScenarioOptions(CLI::App& app, ScenarioOptions& opts, bool withTEnd) {
    // one source, exactly: an option group is CLI11's way to say "one of these"
    auto* source = app.add_option_group("source", "Scenario source (exactly one)");
    source->add_option("--preset", opts.preset, "Preset id (see `heavelab-cli presets`)")
        ->each([&opts](const std::string&) { opts.presetGiven = true; })
        ->type_name("ID");
    source->add_option("--scenario", opts.scenarioFile, "Scenario JSON file")
        ->check(CLI::ExistingFile)
        ->type_name("FILE");
    source->require_option(1);
    app.add_option("--set", opts.sets,
                   "Override a parameter, key=value (repeatable; see `heavelab-cli params`). "
                   "Values: numbers, true/false, choice names, null for derived keys")
        ->take_all()
        ->allow_extra_args(false)
        ->check(CLI::Validator(
            [](std::string& s) -> std::string {
                const auto eq = s.find('=');
                if (eq == std::string::npos || eq == 0)
                    return "expected key=value, got '" +
                           shortenForMessage(s, kMessageFieldChars) + "'";
                return {};
            },
            ""))
        ->type_name("KEY=VALUE");
    if (withTEnd)
        app.add_option("--t-end", opts.tEnd, "Simulated time, s (overrides t_end)")->type_name("S");
}

std::pair<std::string, std::string> splitKeyValue(const std::string& text, const char* option) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
        throw CliError(ExitCode::kBadInput, std::string(option) + ": expected key=value, got '" +
                                                shortenForMessage(text, kMessageFieldChars) + "'");
    return {text.substr(0, eq), text.substr(eq + 1)};
}

namespace {

Scenario loadSource(const ScenarioOptions& opts) {
    try {
        if (opts.presetGiven || !opts.preset.empty()) return presetById(opts.preset);
        return loadScenarioFile(opts.scenarioFile);
    } catch (const CliError&) {
        throw;
    } catch (const std::exception& e) {
        // the model's message names the file/key; keep it, classify it as bad input
        throw CliError(ExitCode::kBadInput, e.what());
    }
}

}  // namespace

Scenario loadLaneScenario(const std::string& text) {
    try {
        if (std::filesystem::is_regular_file(text)) return loadScenarioFile(text);
    } catch (const std::exception& e) {
        throw CliError(ExitCode::kBadInput, "--with '" + text + "': " + e.what());
    }
    for (const auto& p : presets())
        if (p.id == text) return p;
    std::string ids;
    for (const auto& p : presets()) ids += (ids.empty() ? "" : ", ") + p.id;
    throw CliError(ExitCode::kBadInput, "--with '" + text + "': neither a preset id (" + ids +
                                            ") nor an existing scenario file");
}

Scenario resolveScenario(const ScenarioOptions& opts) {
    Scenario sc = loadSource(opts);
    std::string applied;
    for (const auto& s : opts.sets) {
        const auto [key, value] = splitKeyValue(s, "--set");
        try {
            sc.params.setFromString(key, value);
        } catch (const std::invalid_argument& e) {
            throw CliError(ExitCode::kBadInput, e.what());
        }
        applied += " --set " + s;
    }
    if (opts.tEnd) {
        try {
            sc.params.set(P::t_end, *opts.tEnd);
        } catch (const std::invalid_argument& e) {
            throw CliError(ExitCode::kBadInput, std::string("--t-end: ") + e.what());
        }
        applied += " --t-end " + formatNumber(*opts.tEnd);
    }
    // whole-set checks (dt_out <= t_end, tau_d gap, ...) and the timed events against the
    // final t_end (a shortened --t-end may cut them off) before any work starts
    try {
        sc.params.validate();
    } catch (const std::invalid_argument& e) {
        throw CliError(ExitCode::kBadInput, e.what());
    }
    const std::string name =
        opts.scenarioFile.empty() ? "preset " + opts.preset : shortenForMessage(opts.scenarioFile);
    const std::string cut = opts.tEnd ? " (--t-end " + formatNumber(*opts.tEnd) + ")" : "";
    try {
        validateEvents(sc.params, sc.events);
    } catch (const std::invalid_argument& e) {
        throw CliError(ExitCode::kBadInput, name + ": " + e.what() + cut);
    }
    try {
        if (opts.tEnd) checkScenarioScoring(sc, name);  // a file was checked on loading
    } catch (const std::invalid_argument& e) {
        throw CliError(ExitCode::kBadInput, e.what() + cut);
    }
    if (const std::string w = raoRangeWarning(sc.params); !w.empty())
        std::fprintf(stderr, "heavelab-cli: warning: %s\n", w.c_str());
    if (!applied.empty()) {
        sc.description += (sc.description.empty() ? "" : "\n") +
                          std::string("Resolved by heavelab-cli from ") +
                          (opts.presetGiven ? "preset " + opts.preset
                                            : "'" + opts.scenarioFile + "'") +
                          " with" + applied + ".";
    }
    return sc;
}

std::string formatNumber(double v) { return formatValue(v); }

void checkDistinctPaths(const std::vector<NamedPath>& paths) {
    for (std::size_t i = 0; i < paths.size(); ++i) {
        if (paths[i].path.empty()) continue;
        for (std::size_t j = 0; j < i; ++j) {
            if (paths[j].path.empty() || (!paths[i].output && !paths[j].output)) continue;
            bool same = false;
            try {
                same = sameFile(paths[i].path, paths[j].path);
            } catch (const OutputError&) {  // e.g. a symlink loop: opening it reports it
                continue;
            }
            // /dev/null twice is harmless and a common way to discard both
            if (same && resolveOutputPath(paths[i].path) != "/dev/null")
                throw CliError(ExitCode::kBadInput,
                               std::string(paths[i].option) + " '" +
                                   shortenForMessage(paths[i].path) + "' names the same file as " +
                                   paths[j].option +
                                   (paths[j].output || paths[j].option[0] != '-' ? "" : " (an input)") +
                                   "; give each output its own file");
        }
    }
}

namespace {
void onInterrupt(int sig) {
    // async-signal-safe only: unlink the temporary outputs, then leave with 128 + signal
    removeLiveTempFiles();
    _exit(128 + sig);
}
}  // namespace

void installInterruptCleanup() {
#if !defined(_WIN32)
    struct sigaction sa {};
    sa.sa_handler = onInterrupt;
    sigemptyset(&sa.sa_mask);
    sa.sa_flags = 0;
    // a closed terminal (HUP) or reader (PIPE) ends the run as an interrupt does
    for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGPIPE}) sigaction(sig, &sa, nullptr);
#endif
}

bool stderrIsTerminal() {
#if defined(_WIN32)
    return _isatty(_fileno(stderr)) != 0;
#else
    return isatty(fileno(stderr)) != 0;
#endif
}

std::unique_ptr<OutputFile> openOutput(const std::string& path) {
    if (path.empty()) return nullptr;
    try {
        return std::make_unique<OutputFile>(path);
    } catch (const OutputError& e) {
        throw CliError(ExitCode::kIo, e.what());
    }
}

void commitOutput(OutputFile& f) {
    try {
        f.commit();
    } catch (const OutputError& e) {
        throw CliError(ExitCode::kIo, e.what());
    }
}

void writeOutput(const std::string& path, std::string_view text) {
    auto f = openOutput(path);
    f->stream() << text;
    commitOutput(*f);
}

}  // namespace heavelab::cli
