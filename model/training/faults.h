// Named faults an instructor picks from. Each is one timed event (events.h) computed from the
// parameters in force when it is triggered and a size (factor, offset or change, with a default
// and an allowed range). The table in faults.cpp is the one list: each row names the fault, says
// what it changes and carries the maker that builds the event; `heavelab-cli faults --markdown`
// prints it (docs/signals-and-faults.md).
//
// All of them continue the run (no re-balance), so every one is allowed as an event and can be
// triggered live (FaultSpec::live). Values leaving a parameter's allowed range are refused by
// makeFaultEvent (std::invalid_argument naming the fault, the key and the range).
//
// A fault with a physical repair (a sensor recalibrated or reconnected, the compensator reset, a
// valve reopened) says so in FaultSpec::repair; its repair event sets the keys the fault changes
// back to the scenario's start values (makeRepairEvent). Worn seals, harder rock, a rising sea, a
// longer hydraulic line and a changed setpoint have none.
#pragma once

#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include "model/run/events.h"
#include "model/physics/params.h"

namespace heavelab {

enum class FaultId {
    kActuatorFailure,
    kSealWear,
    kAirBankIsolation,
    kSensorGainError,
    kSensorBias,
    kSensorDropout,
    kTransportDelay,
    kSeaStateRising,
    kHardStringer,
    kWobSetpoint,
};

// Appends the fault's parameter changes for the parameters now in force and the size.
using FaultMaker = void (*)(const Params& now, double size, std::vector<std::pair<P, double>>& set);

struct FaultSpec {
    FaultId id;
    std::string_view key;          // "actuator_failure": stable id for files and the CLI
    std::string_view name;         // "actuator failure": menu text, and the event's label
    std::string_view description;  // one or two sentences for the instructor
    std::string_view sizeLabel;    // "factor on F1", "" when the fault has no size
    std::string_view sizeUnit;     // "-", "m/s", "s", "N", "" when no size
    double defaultSize;
    double minSize, maxSize;       // allowed size (before the parameter's own range check)
    bool hasSize;
    bool live;                     // may be triggered mid-run (all continue the run)
    std::string_view effect;       // what it changes, as a formula: "F1 <- F1 * size"
    std::string_view repair;       // the physical repair, "" when there is none
    FaultMaker make;
};

std::span<const FaultSpec> faultTable();
const FaultSpec& faultSpec(FaultId id);
const FaultSpec* findFault(std::string_view key);  // by key or by name; nullptr if unknown

// The event the fault produces at time t (s) from the parameters now in force. label = the
// fault's name, by = kInstructor. Throws std::invalid_argument if size is outside the fault's
// range or the result leaves a parameter's allowed range.
ScenarioEvent makeFaultEvent(FaultId id, const Params& now, double t, double size);
ScenarioEvent makeFaultEvent(FaultId id, const Params& now, double t);  // default size

// The repair of the fault at time t (s): the keys the fault changes, back to their values in
// start (the scenario's start parameters). label = "repair: " + the fault's name, by =
// kInstructor. Throws std::invalid_argument naming the fault if it has no physical repair.
ScenarioEvent makeRepairEvent(FaultId id, const Params& now, const Params& start, double t);

}  // namespace heavelab
