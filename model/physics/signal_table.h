// The one table of the model's output signals (plus the actuator extension x5):
// key, SI unit, quantity, label, how each is read from a Sample, its column in the trajectory
// CSV and its linear form for the small-signal model. The CSV writer, the linear model's outputs,
// the GUI's trace catalog, its run record and the session files iterate this table, so adding a
// signal is its name in Sig, one row in signal_table.cpp and its computation in calcSignals()
// (model/physics/dynamics.cpp).
//   bit load F_c (3.5) N, rope load T2 N, stroke x7 - x1 m, actuator force F_act N,
//   hook load T3 N, lower tension T4 N, sub closure x15 - x13 m, sub force F_sub N,
//   air force F_air N, air pressure F_air/A1 Pa, positions x1, x5, x7, x9, x11, x13, x_b m,
//   bit velocity v_b m/s.
// CSV units: forces in kN, pressure in MPa, lengths in m, velocities in m/s (csvUnit()).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <string_view>

#include "model/physics/signals.h"

namespace heavelab {

struct ModelConstants;  // model_setup.h

enum class Sig : int {
    heave, act_ext, comp, block, upper, lower, bit_pos, bit_vel, stroke,
    bit_load, rope_load, act_force, hook_load, lower_tension, sub_z, sub_force, air_force,
    air_pressure,
    kCount
};
inline constexpr std::size_t kSignalCount = static_cast<std::size_t>(Sig::kCount);

enum class SignalQuantity { kLength, kVelocity, kForce, kPressure };

// The unit a quantity is written in to the trajectory CSV: value = SI * factor.
struct CsvUnit {
    std::string_view unit;
    double factor;
};
CsvUnit csvUnit(SignalQuantity q);

// A signal's small-signal form about the equilibrium: y = row . x + heave x1 + heaveVel x2, with
// row over the full 18-state vector (its x1, x2 entries unused: heave is the linear model's input).
struct LinearForm {
    std::array<double, kStateSize> row{};
    double heave = 0;     // coefficient of x1
    double heaveVel = 0;  // coefficient of x2
};
// Fills the form; false when the signal is not live in this configuration (F_act without the
// actuator, F_sub without the sub).
using Lineariser = bool (*)(const ModelConstants& c, LinearForm& form);

struct SignalSpec {
    Sig id;
    std::string_view key;    // stable name (files, settings, linear-model output): "bit_load"
    std::string_view unit;   // SI unit
    SignalQuantity quantity;
    std::string_view label;  // "bit load F_c"
    double (*read)(const Sample& s);
    std::string_view csvName;  // CSV column name without unit, "" when not in the CSV
    int csvColumn;             // position among the CSV's signal columns (after t), -1 if absent
    Lineariser linearise;      // nullptr when the linear model has no such output
    int linearOutput;          // position among the linear model's outputs, -1 if absent
};

// In Sig order.
std::span<const SignalSpec> signalTable();
const SignalSpec& signalSpec(Sig id);
const SignalSpec* findSignal(std::string_view key);  // nullptr if unknown

}  // namespace heavelab
