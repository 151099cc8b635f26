// Scenario files (JSON, nlohmann-json): metadata + the parameter set of params.h.
//
//   { "schema_version": 1, "id": "A3", "title": "...", "description": "...",
//     "model":   { "D_sea": 1200, "k6": 3.6e6, "k3": null, ... },   // SI units
//     "heave":   { "heave_type": "regular", "heave_amp": 0.6, ... }, // the sea and the vessel
//                (files: "vessel_rao": "rao.csv" with "vessel": "file", "heave_file": "mru.csv"
//                 with "heave_type": "file"; relative to the scenario file's folder)
//     "solver":  { "rtol": 1e-8, "atol": 1e-9, "max_step": 0.05, "dt_out": 0.005, "v_eps": 1e-3 },
//     "metrics": { "t_win0": 100, "f_hf": 1.0 },
//     "t_end": 300 }
//
// Keys that are absent take the defaults of the schema version; saved files list every key so a
// run reproduces bit for bit. Unknown keys, wrong types, NaN and out-of-range values are refused
// with a message naming the key, the value and the allowed range; so are duplicate keys,
// nesting deeper than 32 levels, text after the JSON value and files over 4 MiB. Echoed keys and
// values are shortened (shortenForMessage).
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "model/run/events.h"
#include "model/physics/params.h"
#include "model/training/scoring.h"

namespace heavelab {

// Version 1: no events. Version 2 adds "events" (events.h):
//   "events": [ {"t": 150.0, "set": {"active_on": false}, "label": "actuator failure"}, ... ]
// Files are written as version 1 when they have no events (so v1 files stay v1), else as 2.
inline constexpr int kSchemaVersion = 1;
inline constexpr int kSchemaVersionEvents = 2;
// Scenario files larger than this are refused before parsing (the presets are ~1 kB).
inline constexpr std::size_t kMaxScenarioBytes = 4 * 1024 * 1024;

struct Scenario {
    std::string id;           // preset id or file stem
    std::string title;        // one line: "A3 - active compensation, 1200 m, very hard (Fig. 7)"
    std::string description;  // what it shows
    Params params;
    // in time order; empty for schema version 1. The {} keeps Scenario{id, title, desc, params}
    // free of -Wmissing-field-initializers
    std::vector<ScenarioEvent> events{};
    // schema version 2 only: how the run is assessed (scoring.h); absent = not an exercise
    std::optional<ScoringConfig> scoring{};
};

// Parse JSON text; sourceName is used in error messages. A relative path of the heave section's
// files (vessel_rao, heave_file) is relative to baseDir (empty: the working directory). Throws
// std::invalid_argument.
Scenario parseScenario(std::string_view json, const std::string& sourceName = "scenario",
                       const std::filesystem::path& baseDir = {});
// A file is also checked by checkScenarioScoring.
Scenario loadScenarioFile(const std::filesystem::path& path);
// An exercise's "scoring" section against its own events and t_end: some weight > 0 (else every
// run scores 100), from_s < t_end, each reaction's fault the label of an event or an event
// index. Throws std::invalid_argument "<source>: \"scoring.reactions[0].fault\" = ...". Not part
// of parseScenario: a session's scenario (the events of a run so far) may hold fewer events.
void checkScenarioScoring(const Scenario& scenario, const std::string& sourceName);
// Every key written (derivable keys as null when computed). Deterministic output.
std::string scenarioToJson(const Scenario& scenario);
// Writes with OutputFile (atomic for regular files, symlinks followed, "-" = stdout). Throws
// OutputError (a std::runtime_error) on I/O failure.
void saveScenarioFile(const Scenario& scenario, const std::filesystem::path& path);

// The presets, shipped as resources/scenarios/*.json and compiled in, in menu order.
std::span<const Scenario> presets();
const Scenario& presetById(std::string_view id);  // throws std::invalid_argument listing ids

// Training exercises, shipped as resources/exercises/*.json and compiled in: events
// (faults) and a scoring section, no trainee actions. In id order; id, title and description
// make the menu.
std::span<const Scenario> exercises();
const Scenario& exerciseById(std::string_view id);  // throws std::invalid_argument listing ids
// The same exercise with the right reactions as trainee events (resources/exercises/answers/):
// the model answer for the debrief and the reference score.
const Scenario& exerciseAnswerById(std::string_view id);

}  // namespace heavelab
