// heavelab-cli: the headless front end of the HeaveLab model (no Qt). Subcommands run one
// scenario, sweep a parameter grid, list presets, parameters, signals and faults, print the
// linear modes and the small-signal frequency response, and compare configurations side by side.
// Argument parsing is CLI11's; each subcommand lives in app/cli/.
#include <cstdio>
#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/catalog_commands.h"
#include "cli/cli_common.h"
#include "cli/compare_command.h"
#include "cli/freq_command.h"
#include "cli/info_commands.h"
#include "cli/merge_command.h"
#include "cli/operability_command.h"
#include "cli/run_command.h"
#include "cli/sweep_command.h"
#include "model/run/simulation.h"
#include "model/util/text_limits.h"

#ifndef HEAVELAB_VERSION
#define HEAVELAB_VERSION "unknown"
#endif

namespace {

using heavelab::cli::ExitCode;

// Longest error line: the parts echoed from the input are already cut (key names and values to
// 64 characters); this bounds what CLI11 and the rest echo (a 10 MB option name, ...).
constexpr std::size_t kErrorLineChars = 600;

int fail(ExitCode code, const std::string& what) {
    std::cerr << "heavelab-cli: error: " << heavelab::shortenForMessage(what, kErrorLineChars)
              << '\n';
    return static_cast<int>(code);
}

}  // namespace

int main(int argc, char** argv) {
    namespace hc = heavelab::cli;
    // SIGINT/SIGTERM/SIGHUP/SIGPIPE: remove temporary output files, exit 128 + signal (the
    // targets stay untouched)
    hc::installInterruptCleanup();
    CLI::App app("HeaveLab: drill string with active heave compensation, headless runs, sweeps, "
                 "modal analysis and frequency response",
                 "heavelab-cli");
    app.set_version_flag("--version", "heavelab-cli " HEAVELAB_VERSION);
    app.require_subcommand(1);
    app.footer("Exit codes: 0 ok, 2 bad input (options, parameters, scenario file, impossible "
               "balance,\nan output naming an input or another output), 3 solver failure (or "
               "failed sweep cases),\n4 output file not writable, 1 internal error, 128 + signal "
               "interrupted (130 INT, 143 TERM, 129 HUP, 141 PIPE).\n"
               "Run `heavelab-cli <command> --help` for the options of a command.");
    const std::vector<hc::Command> commands{
        hc::addRunCommand(app),     hc::addSweepCommand(app),   hc::addModesCommand(app),
        hc::addFreqCommand(app),    hc::addCompareCommand(app), hc::addPresetsCommand(app),
        hc::addParamsCommand(app),  hc::addSignalsCommand(app), hc::addFaultsCommand(app),
        hc::addOperabilityCommand(app), hc::addMergeCommand(app)};

    // CLI11 says only "A subcommand is required" for a mistyped command; name it instead
    if (argc > 1 && argv[1][0] != '-') {
        std::string names;
        bool known = false;
        for (const auto& c : commands) {
            names += (names.empty() ? "" : ", ") + c.app->get_name();
            known = known || c.app->check_name(argv[1]);
        }
        if (!known)
            return fail(ExitCode::kBadInput,
                        "unknown command '" +
                            heavelab::shortenForMessage(argv[1], heavelab::kMessageFieldChars) +
                            "' (commands: " + names + ")");
    }

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        return fail(ExitCode::kBadInput, std::string(e.what()) + " (see --help)");
    }

    try {
        for (const auto& c : commands)
            if (c.app->parsed()) c.execute();
        return 0;
    } catch (const hc::CliError& e) {
        return fail(e.code(), e.what());
    } catch (const heavelab::SimulationError& e) {
        return fail(ExitCode::kSolver, "simulation failed at t = " +
                                           hc::formatNumber(e.time()) + " s: " + e.what());
    } catch (const std::invalid_argument& e) {  // parameter and balance errors from the model
        return fail(ExitCode::kBadInput, e.what());
    } catch (const std::exception& e) {
        return fail(ExitCode::kInternal, e.what());
    }
}
