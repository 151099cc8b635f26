// The output-signal table; see signal_table.h. Order must match enum Sig, CSV columns and
// linear-model outputs must not collide (checked below). The linear forms are the output
// equations of calcSignals() differentiated at the equilibrium with the bit in contact:
//   F_c = k6 (y_ref - x_b) - c6 v_b,  T2 = k2 (x7 - x9) + c2 (x8 - x10),  s_c = x7 - x1,
//   T3 = k3 (x9 - x11),  T4 = k4 (x11 - x13),  F_act = k_h (x1 + x5 - x7),
//   F_sub = F_pre + k_bs (x15 - x13) + F_bs (x16 - x14).
#include "model/physics/signal_table.h"

#include "model/physics/model_setup.h"

namespace heavelab {
namespace {

int bitPosState(const ModelConstants& c) { return c.sub ? kX15SubPos : kX13LowerPos; }
int bitVelState(const ModelConstants& c) { return c.sub ? kX16SubVel : kX14LowerVel; }

// clang-format off
constexpr std::array<SignalSpec, kSignalCount> kSignals{{
    {Sig::heave, "heave", "m", SignalQuantity::kLength, "vessel heave x1",
     [](const Sample& s) { return s.s.heave; }, "heave_x1", 0, nullptr, -1},
    {Sig::act_ext, "act_ext", "m", SignalQuantity::kLength, "actuator extension x5",
     [](const Sample& s) { return s.x[kX5ActPos]; }, "", -1, nullptr, -1},
    {Sig::comp, "comp", "m", SignalQuantity::kLength, "compensator x7",
     [](const Sample& s) { return s.s.comp; }, "comp_x7", 1, nullptr, -1},
    {Sig::block, "block", "m", SignalQuantity::kLength, "travelling block x9",
     [](const Sample& s) { return s.s.block; }, "block_x9", 2, nullptr, -1},
    {Sig::upper, "upper", "m", SignalQuantity::kLength, "upper string x11",
     [](const Sample& s) { return s.s.upper; }, "upper_x11", 3, nullptr, -1},
    {Sig::lower, "lower", "m", SignalQuantity::kLength, "lower string x13",
     [](const Sample& s) { return s.s.lower; }, "lower_x13", 4, nullptr, -1},
    {Sig::bit_pos, "bit_pos", "m", SignalQuantity::kLength, "bit x_b",
     [](const Sample& s) { return s.s.bitPos; }, "bit_pos", 5,
     [](const ModelConstants& c, LinearForm& f) {
         f.row[bitPosState(c)] = 1.0;
         return true;
     }, 5},
    {Sig::bit_vel, "bit_vel", "m/s", SignalQuantity::kVelocity, "bit velocity v_b",
     [](const Sample& s) { return s.s.bitVel; }, "", -1, nullptr, -1},
    {Sig::stroke, "stroke", "m", SignalQuantity::kLength, "stroke x7 \u2212 x1",
     [](const Sample& s) { return s.s.stroke; }, "stroke", 6,
     [](const ModelConstants&, LinearForm& f) {
         f.row[kX7CompPos] = 1.0;
         f.heave = -1.0;
         return true;
     }, 2},
    {Sig::bit_load, "bit_load", "N", SignalQuantity::kForce, "bit load F_c",
     [](const Sample& s) { return s.s.bitLoad; }, "bit_load", 7,
     [](const ModelConstants& c, LinearForm& f) {
         f.row[bitPosState(c)] = -c.k6;
         f.row[bitVelState(c)] = -c.c6;
         return true;
     }, 0},
    {Sig::rope_load, "rope_load", "N", SignalQuantity::kForce, "wire-rope load T2",
     [](const Sample& s) { return s.s.ropeLoad; }, "rope_load", 8,
     [](const ModelConstants& c, LinearForm& f) {
         f.row[kX7CompPos] = c.k2;
         f.row[kX9BlockPos] = -c.k2;
         f.row[kX8CompVel] = c.c2;
         f.row[kX10BlockVel] = -c.c2;
         return true;
     }, 1},
    {Sig::act_force, "act_force", "N", SignalQuantity::kForce, "actuator force F_act",
     [](const Sample& s) { return s.s.actForce; }, "act_force", 9,
     [](const ModelConstants& c, LinearForm& f) {
         f.row[kX5ActPos] = c.kh;
         f.row[kX7CompPos] = -c.kh;
         f.heave = c.kh;
         return c.active;
     }, 7},
    {Sig::hook_load, "hook_load", "N", SignalQuantity::kForce, "hook load T3",
     [](const Sample& s) { return s.s.hookLoad; }, "hook_load_T3", 10,
     [](const ModelConstants& c, LinearForm& f) {
         f.row[kX9BlockPos] = c.depth.k3;
         f.row[kX11UpperPos] = -c.depth.k3;
         return true;
     }, 3},
    {Sig::lower_tension, "lower_tension", "N", SignalQuantity::kForce, "lower-string tension T4",
     [](const Sample& s) { return s.s.lowerTension; }, "lower_T4", 11,
     [](const ModelConstants& c, LinearForm& f) {
         f.row[kX11UpperPos] = c.depth.k4;
         f.row[kX13LowerPos] = -c.depth.k4;
         return true;
     }, 4},
    {Sig::sub_z, "sub_z", "m", SignalQuantity::kLength, "sub closure x15 \u2212 x13",
     [](const Sample& s) { return s.s.subZ; }, "sub_z", 13, nullptr, -1},
    {Sig::sub_force, "sub_force", "N", SignalQuantity::kForce, "sub force F_sub",
     [](const Sample& s) { return s.s.subForce; }, "sub_force", 14,
     [](const ModelConstants& c, LinearForm& f) {
         f.row[kX15SubPos] = c.kbs;
         f.row[kX13LowerPos] = -c.kbs;
         f.row[kX16SubVel] = c.Fbs;
         f.row[kX14LowerVel] = -c.Fbs;
         return c.sub;
     }, 8},
    {Sig::air_force, "air_force", "N", SignalQuantity::kForce, "air-spring force F_air",
     [](const Sample& s) { return s.s.airForce; }, "", -1, nullptr, -1},
    {Sig::air_pressure, "air_pressure", "Pa", SignalQuantity::kPressure, "air pressure p",
     [](const Sample& s) { return s.s.airPressure; }, "air_pressure", 12, nullptr, -1},
}};
// clang-format on

constexpr bool inOrder() {
    for (std::size_t i = 0; i < kSignals.size(); ++i)
        if (static_cast<std::size_t>(kSignals[i].id) != i) return false;
    return true;
}
static_assert(inOrder(), "kSignals must be in Sig order");

// Each position used at most once, and a CSV column has a name.
constexpr bool positionsDistinct() {
    for (std::size_t i = 0; i < kSignals.size(); ++i) {
        const SignalSpec& a = kSignals[i];
        if ((a.csvColumn >= 0) == a.csvName.empty()) return false;
        if ((a.linearOutput >= 0) != (a.linearise != nullptr)) return false;
        for (std::size_t j = i + 1; j < kSignals.size(); ++j) {
            const SignalSpec& b = kSignals[j];
            if (a.csvColumn >= 0 && a.csvColumn == b.csvColumn) return false;
            if (a.linearOutput >= 0 && a.linearOutput == b.linearOutput) return false;
        }
    }
    return true;
}
static_assert(positionsDistinct(), "kSignals: CSV columns and linear outputs must not collide");

}  // namespace

CsvUnit csvUnit(SignalQuantity q) {
    switch (q) {
        case SignalQuantity::kLength: return {"m", 1.0};
        case SignalQuantity::kVelocity: return {"m/s", 1.0};
        case SignalQuantity::kForce: return {"kN", 1e-3};
        case SignalQuantity::kPressure: return {"MPa", 1e-6};
    }
    return {"", 1.0};
}

std::span<const SignalSpec> signalTable() { return kSignals; }
const SignalSpec& signalSpec(Sig id) { return kSignals[static_cast<std::size_t>(id)]; }

const SignalSpec* findSignal(std::string_view key) {
    for (const SignalSpec& s : kSignals)
        if (s.key == key) return &s;
    return nullptr;
}

}  // namespace heavelab
