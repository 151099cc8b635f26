// Session files (record and replay): ONE file holding what a training run was and what
// it produced — the scenario it started from, every event of the run (the scenario's own, the
// instructor's, the trainee's console actions), the trainee's actions as (time, key, value), the
// final score and the record: every output sample, all signals of the model's signal table, as
// float64. Qt-free (std + nlohmann-json); written atomically through model/util/output_file.h.
//
// Layout (version 2; all integers little-endian):
//   offset 0   16 bytes  "HEAVELAB-SESSION"                       magic
//   offset 16  u32       format version (2; version 1 files are read too)
//   offset 20  u32       0 (reserved)
//   offset 24  u64       H = length of the JSON header in bytes
//   offset 32  H bytes   JSON header (UTF-8), see below
//   then       rows * columns float64 (IEEE 754, little-endian), row-major: row k is t = k * dt
//   then       u64       FNV-1a 64 of the header and the float64 block (version 1: of the block
//                        only); detects damage, not tampering
// Header: {"format": "heavelab-session", "version": 1,
//          "scenario": <scenario file JSON: start parameters, t_end = time of the last row,
//                       events = every event of the run in time order>,
//          "event_sources": ["scenario" | "instructor" | "trainee", ...]  (parallel to events),
//          (read with the scenario files' checks: nesting at most 32 deep, no key twice)
//          "actions": [{"t": s, "key": "active_on", "value": 0, "label": "..."}, ...],
//          "edits": [{"t": s, "keys": ["k6"]}, ...]   live parameter-panel edits (not events),
//          "backtracks": [{"t": s, "from": s}, ...]  (optional; absent = none) the instructor went
//                        back to the snapshot at t from the time "from"; the record after t is the
//                        run continued from that snapshot,
//          "score": {...} | null  (as `heavelab-cli run --score` prints it),
//          "trainee": "name or ID", "instructor": "name"  (optional; absent = not recorded),
//          "record": {"dt": s, "rows": N, "columns": ["heave", ...], "encoding": "float64le"}}
// A session with no "edits" re-runs exactly: `heavelab-cli run` of its scenario reproduces the
// record bit for bit (the trainee's actions are events of the run, Simulation::addEvent). One
// whose edits are all snapshots re-runs exactly too, with the solver restarted at each snapshot
// as the live run restarted it and each backtrack replayed as a restore of that snapshot
// (session_rerun.h). Other live edits are applied between samples instead of as events; they are
// kept for the debrief, and the file says the re-run is then only close. "backtracks" is
// optional so that older files (without it) load as sessions without backtracks; a reader that
// predates it ignores it, so the version stays 2.
// Loading refuses, with one line naming what is wrong: a short or truncated file, a bad magic,
// a newer version, a bad header (JSON, a missing or mistyped field, a bad scenario), columns that
// are not this program's signal table, a record of the wrong length, a checksum mismatch, and
// anything that is not a regular file (a FIFO, a device).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "model/io/scenario.h"

namespace heavelab::ui {

inline constexpr std::uint32_t kSessionFormatVersion = 2;
inline constexpr std::string_view kSessionMagic = "HEAVELAB-SESSION";
inline constexpr std::size_t kSessionPreambleBytes = 32;
// Headers larger than this are refused before parsing (a header is a few kB; a scenario file is
// capped at 4 MiB, events and actions add little).
inline constexpr std::uint64_t kMaxSessionHeaderBytes = 16u * 1024u * 1024u;

struct SessionAction {
    double t = 0;       // s: when it took effect (an event of the run)
    std::string key;    // parameter key
    double value = 0;   // SI
    std::string label;  // as in the event log ("slack off to 70 kN")
    bool operator==(const SessionAction&) const = default;
};

// The "keys" of an edit that changed no parameter: what the instructor did between samples.
inline constexpr std::string_view kSessionEditSnapshot = "(snapshot)";
inline constexpr std::string_view kSessionEditReschedule = "(timeline re-scheduled)";
inline constexpr std::string_view kSessionEditTriggerNow = "(instructor: triggered now)";

struct SessionEdit {
    double t = 0;
    std::vector<std::string> keys;
    bool operator==(const SessionEdit&) const = default;
    bool isSnapshot() const { return keys.size() == 1 && keys.front() == kSessionEditSnapshot; }
};

// The instructor went back to the snapshot taken at t, from the run's time `from`.
struct SessionBacktrack {
    double t = 0;     // s: the snapshot's time, where the run continued from
    double from = 0;  // s: the time the run had reached when it went back
    bool operator==(const SessionBacktrack&) const = default;
};

// Who ran the exercise: asked at its start, written into the session's header.
struct SessionPeople {
    std::string trainee;     // name or ID
    std::string instructor;
};

struct SessionData {
    Scenario scenario;                       // start parameters; events = all events of the run
    std::vector<std::string> eventSources;   // parallel to scenario.events
    std::vector<SessionAction> actions;
    std::vector<SessionEdit> edits;
    std::vector<SessionBacktrack> backtracks;  // in the order they were made
    std::string scoreJson;                   // "" = no score
    std::string trainee;                     // name or ID; "" = not recorded
    std::string instructor;                  // "" = not recorded
    double dt = 0.005;
    long rows = 0;
    std::vector<double> samples;             // rows * columns(), row-major, signal-table order

    static std::size_t columns();
    const double* row(long k) const { return samples.data() + static_cast<std::size_t>(k) * columns(); }
    double time(long k) const { return static_cast<double>(k) * dt; }
    // Snapshots and backtracks are replayed exactly (session_rerun.h); any other edit is not.
    bool exactRerun() const;
    std::size_t snapshotCount() const;
};

std::string sessionToBytes(const SessionData& s);
// Throws std::invalid_argument with a one-line message ("session.hls: truncated: ...").
SessionData sessionFromBytes(std::string_view bytes, const std::string& sourceName = "session");
// Atomic (OutputFile); throws OutputError.
void saveSessionFile(const SessionData& s, const std::filesystem::path& path);
// Refuses files larger than the header plus kMaxSessionRecordBytes. Throws std::invalid_argument.
inline constexpr std::uint64_t kMaxSessionRecordBytes = std::uint64_t{8} << 30;
SessionData loadSessionFile(const std::filesystem::path& path);

}  // namespace heavelab::ui
