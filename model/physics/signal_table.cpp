// The output-signal table; see signal_table.h. Order must match enum Sig (checked below).
#include "model/physics/signal_table.h"

#include <array>

namespace heavelab {
namespace {

constexpr std::array<SignalSpec, kSignalCount> kSignals{{
    {Sig::heave, "heave", "m", "vessel heave x1", [](const Sample& s) { return s.s.heave; }},
    {Sig::act_ext, "act_ext", "m", "actuator extension x5",
     [](const Sample& s) { return s.x[kX5ActPos]; }},
    {Sig::comp, "comp", "m", "compensator x7", [](const Sample& s) { return s.s.comp; }},
    {Sig::block, "block", "m", "travelling block x9", [](const Sample& s) { return s.s.block; }},
    {Sig::upper, "upper", "m", "upper string x11", [](const Sample& s) { return s.s.upper; }},
    {Sig::lower, "lower", "m", "lower string x13", [](const Sample& s) { return s.s.lower; }},
    {Sig::bit_pos, "bit_pos", "m", "bit x_b", [](const Sample& s) { return s.s.bitPos; }},
    {Sig::bit_vel, "bit_vel", "m/s", "bit velocity v_b", [](const Sample& s) { return s.s.bitVel; }},
    {Sig::stroke, "stroke", "m", "stroke x7 \u2212 x1", [](const Sample& s) { return s.s.stroke; }},
    {Sig::bit_load, "bit_load", "N", "bit load F_c", [](const Sample& s) { return s.s.bitLoad; }},
    {Sig::rope_load, "rope_load", "N", "wire-rope load T2",
     [](const Sample& s) { return s.s.ropeLoad; }},
    {Sig::act_force, "act_force", "N", "actuator force F_act",
     [](const Sample& s) { return s.s.actForce; }},
    {Sig::hook_load, "hook_load", "N", "hook load T3", [](const Sample& s) { return s.s.hookLoad; }},
    {Sig::lower_tension, "lower_tension", "N", "lower-string tension T4",
     [](const Sample& s) { return s.s.lowerTension; }},
    {Sig::sub_z, "sub_z", "m", "sub closure x15 \u2212 x13", [](const Sample& s) { return s.s.subZ; }},
    {Sig::sub_force, "sub_force", "N", "sub force F_sub",
     [](const Sample& s) { return s.s.subForce; }},
    {Sig::air_force, "air_force", "N", "air-spring force F_air",
     [](const Sample& s) { return s.s.airForce; }},
    {Sig::air_pressure, "air_pressure", "Pa", "air pressure p",
     [](const Sample& s) { return s.s.airPressure; }},
}};

constexpr bool inOrder() {
    for (std::size_t i = 0; i < kSignals.size(); ++i)
        if (static_cast<std::size_t>(kSignals[i].id) != i) return false;
    return true;
}
static_assert(inOrder(), "kSignals must be in Sig order");

}  // namespace

std::span<const SignalSpec> signalTable() { return kSignals; }
const SignalSpec& signalSpec(Sig id) { return kSignals[static_cast<std::size_t>(id)]; }

const SignalSpec* findSignal(std::string_view key) {
    for (const SignalSpec& s : kSignals)
        if (s.key == key) return &s;
    return nullptr;
}

}  // namespace heavelab
