// The named-fault table and the events it produces (faults.h).
#include "model/training/faults.h"

#include <array>
#include <stdexcept>
#include <string>

#include "model/physics/model_setup.h"
#include "model/training/wob_setpoint.h"

namespace heavelab {
namespace {

using F = FaultId;

// clang-format off
constexpr std::array<FaultSpec, 10> kFaults{{
    {F::kActuatorFailure, "actuator_failure", "actuator failure",
     "The active heave compensator trips: the actuator is bypassed and the compensator works "
     "passively (air spring only).", "", "", 0, 0, 0, false, true},
    {F::kSealWear, "seal_wear", "seal wear",
     "The compensator seals wear: their Coulomb friction F1 is multiplied by the size.",
     "factor on F1", "-", 2.0, 1.0, 10.0, true, true},
    {F::kAirBankIsolation, "air_bank_isolation", "air-bank isolation",
     "The air bank is valved off: only the cylinders' gas is left, V0 is multiplied by the size "
     "and the air spring stiffens.", "factor on V0", "-", 0.2, 0.05, 1.0, true, true},
    {F::kSensorGainError, "sensor_gain_error", "heave-sensor gain error",
     "The motion sensor feeding the feed-forward reads the heave rate and acceleration times the "
     "size (the vessel still heaves).", "sensor gain", "-", 0.8, 0.0, 2.0, true, true},
    {F::kSensorBias, "sensor_bias", "heave-sensor bias",
     "The measured heave rate gets an offset (m/s); the swash integrator and the actuator drift "
     "until the washout balances it.", "rate bias", "m/s", 0.005, -0.5, 0.5, true, true},
    {F::kSensorDropout, "sensor_dropout", "heave-sensor dropout",
     "The motion sensor holds its last value: the feed-forward sees no heave.", "", "", 0, 0, 0,
     false, true},
    {F::kTransportDelay, "transport_delay", "transport delay increase",
     "The hydraulic transport delay tau_d grows by the size; the feed-forward is not retuned.",
     "added delay", "s", 0.05, 0.0, 0.15, true, true},
    {F::kSeaStateRising, "sea_state_rising", "sea state rising",
     "The heave amplitude (regular sea) or Hs (JONSWAP) is multiplied by the size; the new sea "
     "fades in over one wave period.", "factor on the sea", "-", 2.0, 0.0, 10.0, true, true},
    {F::kHardStringer, "hard_stringer", "hard stringer",
     "The bit meets harder rock: the formation stiffness k6 is multiplied by the size (same bit "
     "weight).", "factor on k6", "-", 3.0, 0.01, 100.0, true, true},
    {F::kWobSetpoint, "wob_setpoint", "WOB setpoint change",
     "The static bit load is changed by the size (N): drill line slacked off (+) or picked up "
     "(-), i.e. the formation trim y_ref_offset.", "change of WOB", "N", 20000, -500000, 500000,
     true, true},
}};
// clang-format on

constexpr bool tableInOrder() {
    for (std::size_t i = 0; i < kFaults.size(); ++i)
        if (static_cast<std::size_t>(kFaults[i].id) != i) return false;
    return true;
}
static_assert(tableInOrder(), "kFaults must list faults in FaultId order");

}  // namespace

std::span<const FaultSpec> faultTable() { return kFaults; }
const FaultSpec& faultSpec(FaultId id) { return kFaults[static_cast<std::size_t>(id)]; }

const FaultSpec* findFault(std::string_view key) {
    for (const auto& f : kFaults)
        if (f.key == key || f.name == key) return &f;
    return nullptr;
}

ScenarioEvent makeFaultEvent(FaultId id, const Params& now, double t) {
    return makeFaultEvent(id, now, t, faultSpec(id).defaultSize);
}

ScenarioEvent makeFaultEvent(FaultId id, const Params& now, double t, double size) {
    const FaultSpec& f = faultSpec(id);
    const std::string who = "fault \"" + std::string(f.name) + "\"";
    if (f.hasSize && !(size >= f.minSize && size <= f.maxSize))
        throw std::invalid_argument(who + ": size " + formatValue(size) +
                                    " is outside the allowed range [" + formatValue(f.minSize) +
                                    ", " + formatValue(f.maxSize) + "]" +
                                    (f.sizeUnit == "-" ? "" : " " + std::string(f.sizeUnit)));
    ScenarioEvent e;
    e.t = t;
    e.label = std::string(f.name);
    auto put = [&](P k, double v) { e.set.emplace_back(k, v); };
    switch (id) {
        case F::kActuatorFailure: put(P::active_on, 0.0); break;
        case F::kSealWear: put(P::F1, now[P::F1] * size); break;
        case F::kAirBankIsolation: put(P::V0, now[P::V0] * size); break;
        case F::kSensorGainError: put(P::sensor_gain, size); break;
        case F::kSensorBias: put(P::sensor_bias, size); break;
        case F::kSensorDropout: put(P::sensor_hold, 1.0); break;
        case F::kTransportDelay:
            put(P::tau_d, now[P::tau_d] > 0.0 ? now[P::tau_d] + size : std::max(size, 0.01));
            break;
        case F::kSeaStateRising:
            if (now.heaveType() == HeaveType::kRegular) put(P::heave_amp, now[P::heave_amp] * size);
            else put(P::Hs, now[P::Hs] * size);
            break;
        case F::kHardStringer: put(P::k6, now[P::k6] * size); break;
        case F::kWobSetpoint: {
            const ModelConstants c = buildModelConstants(now);
            put(P::y_ref_offset, trimForWob(now, c, wobSetpoint(now, c) + size));
            break;
        }
    }
    try {
        (void)applyEvent(now, e);  // range check of the new values
    } catch (const std::invalid_argument& err) {
        throw std::invalid_argument(who + " of size " + formatValue(size) + ": " + err.what());
    }
    return e;
}

}  // namespace heavelab
