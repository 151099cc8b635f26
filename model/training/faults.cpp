// The named-fault table and the events it produces (faults.h). Each row carries its maker: the
// parameter changes the fault makes, from the parameters in force and the size.
#include "model/training/faults.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>

#include "model/physics/model_setup.h"
#include "model/training/wob_setpoint.h"

namespace heavelab {
namespace {

using F = FaultId;
using Set = std::vector<std::pair<P, double>>;

// clang-format off
constexpr auto kFaults = std::to_array<FaultSpec>({
    {F::kActuatorFailure, "actuator_failure", "actuator failure",
     "The active heave compensator trips: the actuator is bypassed and the compensator works "
     "passively (air spring only).", "", "", 0, 0, 0, false, true,
     "active_on = 0", "the compensator is reset: active_on back to its start value",
     [](const Params&, double, Set& set) { set.emplace_back(P::active_on, 0.0); }},
    {F::kSealWear, "seal_wear", "seal wear",
     "The compensator seals wear: their Coulomb friction F1 is multiplied by the size.",
     "factor on F1", "-", 2.0, 1.0, 10.0, true, true,
     "F1 <- F1 * size", "",
     [](const Params& now, double size, Set& set) { set.emplace_back(P::F1, now[P::F1] * size); }},
    {F::kAirBankIsolation, "air_bank_isolation", "air-bank isolation",
     "The air bank is valved off: only the cylinders' gas is left, V0 is multiplied by the size "
     "and the air spring stiffens.", "factor on V0", "-", 0.2, 0.05, 1.0, true, true,
     "V0 <- V0 * size (cylinder gas only: k_air = kappa p0 A1^2/V0 rises)",
     "the air-bank valve is reopened: V0 back to its start value (p0 re-referenced, the air force "
     "continuous)",
     [](const Params& now, double size, Set& set) { set.emplace_back(P::V0, now[P::V0] * size); }},
    {F::kSensorGainError, "sensor_gain_error", "heave-sensor gain error",
     "The motion sensor feeding the feed-forward reads the heave rate and acceleration times the "
     "size (the vessel still heaves).", "sensor gain", "-", 0.8, 0.0, 2.0, true, true,
     "sensor_gain <- size", "the sensor is recalibrated: sensor_gain back to its start value",
     [](const Params&, double size, Set& set) { set.emplace_back(P::sensor_gain, size); }},
    {F::kSensorBias, "sensor_bias", "heave-sensor bias",
     "The measured heave rate gets an offset (m/s); the swash integrator and the actuator drift "
     "until the washout balances it.", "rate bias", "m/s", 0.005, -0.5, 0.5, true, true,
     "sensor_bias <- size (measured heave rate)",
     "the sensor is recalibrated: sensor_bias back to its start value",
     [](const Params&, double size, Set& set) { set.emplace_back(P::sensor_bias, size); }},
    {F::kSensorDropout, "sensor_dropout", "heave-sensor dropout",
     "The motion sensor holds its last value: the feed-forward sees no heave.", "", "", 0, 0, 0,
     false, true,
     "sensor_hold = 1 (the measurement holds)",
     "the sensor is reconnected: sensor_hold back to its start value",
     [](const Params&, double, Set& set) { set.emplace_back(P::sensor_hold, 1.0); }},
    {F::kTransportDelay, "transport_delay", "transport delay increase",
     "The hydraulic transport delay tau_d grows by the size; the feed-forward is not retuned.",
     "added delay", "s", 0.05, 0.0, 0.15, true, true,
     "tau_d <- tau_d + size (from tau_d = 0, the delay switched off: size, at least 0.01 s)", "",
     [](const Params& now, double size, Set& set) {
         const double tau = now[P::tau_d];
         set.emplace_back(P::tau_d, tau > 0.0 ? tau + size : std::max(size, 0.01));
     }},
    {F::kSeaStateRising, "sea_state_rising", "sea state rising",
     "The heave amplitude (regular sea) or Hs (JONSWAP) is multiplied by the size; the new sea "
     "fades in over one wave period.", "factor on the sea", "-", 2.0, 0.0, 10.0, true, true,
     "heave_amp <- heave_amp * size (regular) or Hs <- Hs * size (JONSWAP); cross-fade over one "
     "period",
     "",
     [](const Params& now, double size, Set& set) {
         if (now.heaveType() == HeaveType::kRegular)
             set.emplace_back(P::heave_amp, now[P::heave_amp] * size);
         else
             set.emplace_back(P::Hs, now[P::Hs] * size);
     }},
    {F::kHardStringer, "hard_stringer", "hard stringer",
     "The bit meets harder rock: the formation stiffness k6 is multiplied by the size (same bit "
     "weight).", "factor on k6", "-", 3.0, 0.01, 100.0, true, true,
     "k6 <- k6 * size (y_ref re-balanced for the same W)", "",
     [](const Params& now, double size, Set& set) { set.emplace_back(P::k6, now[P::k6] * size); }},
    {F::kWobSetpoint, "wob_setpoint", "WOB setpoint change",
     "The static bit load is changed by the size (N): drill line slacked off (+) or picked up "
     "(-), i.e. the formation trim y_ref_offset.", "change of WOB", "N", 20000, -500000, 500000,
     true, true,
     "y_ref_offset <- trimForWob(now, setpoint + size): the static bit load moves by size", "",
     [](const Params& now, double size, Set& set) {
         const ModelConstants c = buildModelConstants(now);
         set.emplace_back(P::y_ref_offset, trimForWob(now, c, wobSetpoint(now, c) + size));
     }},
});
// clang-format on


constexpr bool tableInOrder() {
    for (std::size_t i = 0; i < kFaults.size(); ++i)
        if (static_cast<std::size_t>(kFaults[i].id) != i) return false;
    return true;
}
static_assert(tableInOrder(), "kFaults must list faults in FaultId order");

constexpr bool everyFaultHasAMaker() {
    for (const FaultSpec& f : kFaults)
        if (f.make == nullptr || f.effect.empty()) return false;
    return true;
}
static_assert(everyFaultHasAMaker(), "kFaults: every row needs its effect and maker");

}  // namespace

std::span<const FaultSpec> faultTable() { return kFaults; }
const FaultSpec& faultSpec(FaultId id) { return kFaults[static_cast<std::size_t>(id)]; }

const FaultSpec* findFault(std::string_view key) {
    for (const auto& f : kFaults)
        if (f.key == key || f.name == key) return &f;
    return nullptr;
}

ScenarioEvent makeRepairEvent(FaultId id, const Params& now, const Params& start, double t) {
    const FaultSpec& f = faultSpec(id);
    if (f.repair.empty())
        throw std::invalid_argument("fault \"" + std::string(f.name) + "\" has no repair");
    // the keys the fault changes (its maker at the default size), with the start values
    ScenarioEvent e;
    e.t = t;
    e.label = "repair: " + std::string(f.name);
    f.make(now, f.defaultSize, e.set);
    for (auto& [key, value] : e.set) value = start[key];
    // the active system back on holds the stroke it finds, as the console's switch does
    const ModelConstants c = buildModelConstants(now);
    if (!c.active && applyEvent(now, e).flag(P::active_on)) {
        const double hold = heldStrokeOnEngage(now, c);
        if (hold != now[P::stroke_hold]) e.set.emplace_back(P::stroke_hold, hold);
    }
    return e;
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
    f.make(now, size, e.set);
    try {
        (void)applyEvent(now, e);  // range check of the new values
    } catch (const std::invalid_argument& err) {
        throw std::invalid_argument(who + " of size " + formatValue(size) + ": " + err.what());
    }
    return e;
}

}  // namespace heavelab
