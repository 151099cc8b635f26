// Named faults an instructor picks from (issue 10). Each is one timed event (events.h) computed
// from the parameters in force when it is triggered, with a default size:
//
//   actuator_failure    active_on = 0                                  (size unused)
//   seal_wear           F1 <- F1 * size                                (size: factor, default 2)
//   air_bank_isolation  V0 <- V0 * size (cylinder gas only: k_air = kappa p0 A1^2/V0 rises)
//                                                                       (size: factor, default 0.2)
//   sensor_gain_error   sensor_gain <- size                            (default 0.8)
//   sensor_bias         sensor_bias <- size (m/s, measured heave rate) (default 0.005 m/s)
//   sensor_dropout      sensor_hold = 1 (the measurement holds)        (size unused)
//   transport_delay     tau_d <- tau_d + size (tau_d = 0 is the delay switched off: it becomes
//                       size, at least 0.01 s); the feed-forward gains are not retuned
//                                                                       (s, default 0.05 s)
//   sea_state_rising    heave_amp <- heave_amp * size (regular) or Hs <- Hs * size (JONSWAP);
//                       the new sea cross-fades over one period (model/README, decision 4)
//                                                                       (factor, default 2)
//   hard_stringer       k6 <- k6 * size (y_ref re-balanced for the same W, decision 3)
//                                                                       (factor, default 3)
//   wob_setpoint        y_ref_offset <- trimForWob(now, setpoint + size): the static bit load
//                       moves by size (N, default +20 kN; wob_setpoint.h)
//
// All of them continue the run (no re-balance), so every one is allowed as an event and can be
// triggered live (FaultSpec::live). Values leaving a parameter's allowed range are refused by
// makeFaultEvent (std::invalid_argument naming the fault, the key and the range).
#pragma once

#include <span>
#include <string_view>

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
};

std::span<const FaultSpec> faultTable();
const FaultSpec& faultSpec(FaultId id);
const FaultSpec* findFault(std::string_view key);  // by key or by name; nullptr if unknown

// The event the fault produces at time t (s) from the parameters now in force. label = the
// fault's name, by = kInstructor. Throws std::invalid_argument if size is outside the fault's
// range or the result leaves a parameter's allowed range.
ScenarioEvent makeFaultEvent(FaultId id, const Params& now, double t, double size);
ScenarioEvent makeFaultEvent(FaultId id, const Params& now, double t);  // default size

}  // namespace heavelab
