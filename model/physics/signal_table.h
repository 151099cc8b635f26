// The one table of output signals (model-spec section 12.1, plus the actuator extension x5):
// key, SI unit, label and how each is read from a Sample. The GUI's trace catalog, its run
// record and any other consumer iterate this table, so adding a signal is one row here plus its
// computation in calcSignals() (model/dynamics.cpp).
//   bit load F_c (3.5) N, rope load T2 N, stroke x7 - x1 m, actuator force F_act N,
//   hook load T3 N, lower tension T4 N, sub closure x15 - x13 m, sub force F_sub N,
//   air force F_air N, air pressure F_air/A1 Pa, positions x1, x5, x7, x9, x11, x13, x_b m,
//   bit velocity v_b m/s.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "model/physics/signals.h"

namespace heavelab {

enum class Sig : int {
    heave, act_ext, comp, block, upper, lower, bit_pos, bit_vel, stroke,
    bit_load, rope_load, act_force, hook_load, lower_tension, sub_z, sub_force, air_force,
    air_pressure,
    kCount
};
inline constexpr std::size_t kSignalCount = static_cast<std::size_t>(Sig::kCount);

struct SignalSpec {
    Sig id;
    std::string_view key;    // stable name (files, settings): "bit_load"
    std::string_view unit;   // SI unit
    std::string_view label;  // "bit load F_c"
    double (*read)(const Sample& s);
};

// In Sig order.
std::span<const SignalSpec> signalTable();
const SignalSpec& signalSpec(Sig id);
const SignalSpec* findSignal(std::string_view key);  // nullptr if unknown

}  // namespace heavelab
