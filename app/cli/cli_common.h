// Shared pieces of the heavelab-cli subcommands: exit codes, the error type that carries one,
// the scenario-source options (--preset | --scenario, --set, --t-end) and number formatting.
#pragma once

#include <memory>
#include <string_view>

#include "model/util/output_file.h"

#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "model/io/scenario.h"
#include "model/study/study_file.h"

namespace heavelab::cli {

// Process exit codes (documented in `heavelab-cli --help`).
enum class ExitCode : int {
    kOk = 0,
    kInternal = 1,    // unexpected exception
    kBadInput = 2,    // command line, parameters, scenario files, impossible balance
    kSolver = 3,      // CVODE failure or non-finite state
    kIo = 4,          // an output file could not be written
};

// An error with a chosen exit code; the message is printed as "heavelab-cli: error: <what>".
class CliError : public std::runtime_error {
public:
    CliError(ExitCode code, const std::string& what) : std::runtime_error(what), code_(code) {}
    ExitCode code() const { return code_; }
private:
    ExitCode code_;
};

// A registered subcommand and what to do when it was the one parsed. Execution happens after
// CLI11 has finished parsing, so parse errors and run errors are reported separately.
struct Command {
    CLI::App* app = nullptr;
    std::function<void()> execute;
};

// Where a command's parameter set comes from, in the order it is applied:
// preset or scenario file, then every --set in command-line order, then --t-end.
struct ScenarioOptions {
    std::string preset;
    bool presetGiven = false;  // --preset was on the command line (even as '')
    std::string scenarioFile;
    std::vector<std::string> sets;  // "key=value"
    std::optional<double> tEnd;
};

// Adds --preset/--scenario (exactly one required) and --set; --t-end only if withTEnd.
void addScenarioOptions(CLI::App& app, ScenarioOptions& opts, bool withTEnd);

// Loads the source and applies the overrides through the validated Params setters. The
// description records the overrides so a saved scenario says where it came from.
// Throws CliError(kBadInput) naming the offending option.
Scenario resolveScenario(const ScenarioOptions& opts);

// A lane given as --with TEXT: an existing scenario file, else a preset id; throws
// CliError(kBadInput) "--with 'TEXT': ..." naming the presets.
Scenario loadLaneScenario(const std::string& text);

// Splits "key=value" at the first '='; throws CliError(kBadInput) if malformed.
std::pair<std::string, std::string> splitKeyValue(const std::string& text, const char* option);

// Shortest round-trip representation (std::to_chars), "nan"/"inf" as such.
std::string formatNumber(double v);
// CSV fields (RFC 4180), the model's one implementation: csvQuote double-quotes with inner
// quotes doubled; csvField leaves safe text as is, else quotes it.
using study::csvField;
using study::csvQuote;

// True when stderr is an interactive terminal (progress then redraws one line).
bool stderrIsTerminal();

// One named file of a command: an input (--scenario) or an output (--csv, ...).
struct NamedPath {
    const char* option;
    std::string path;  // empty = not given
    bool output;
};
// Refuses (CliError kBadInput) an output that names an input or another output: the same path
// after following symlinks, or the same existing file. "-" (stdout) may be used once.
void checkDistinctPaths(const std::vector<NamedPath>& paths);

// Installs SIGINT/SIGTERM/SIGHUP/SIGPIPE handlers that remove live temporary output files and
// exit 128 + the signal (130, 143, 129, 141).
void installInterruptCleanup();

// Outputs through the model's one atomic writer (model/output_file.h); I/O errors become
// CliError(kIo) naming the path. openOutput("") is nullptr (no such output).
std::unique_ptr<OutputFile> openOutput(const std::string& path);
void commitOutput(OutputFile& f);
void writeOutput(const std::string& path, std::string_view text);

}  // namespace heavelab::cli
