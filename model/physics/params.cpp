// The parameter table (defaults and sources), with the allowed ranges HeaveLab enforces. Ranges
// are physical plausibility bounds chosen so that the model stays inside its validity
// (docs/model.md, section "Parameter ranges"); the given ranges (D_sea
// 50-3000 m, D_drill 300-6000 m, tau_d 0 or 0.01-0.15 s) are used as stated.
#include "model/physics/params.h"

#include "model/physics/heave_record.h"
#include "model/physics/vessel_rao.h"
#include "model/util/text_limits.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace heavelab {
namespace {

using K = ParamKind;
using G = ParamGroup;
using S = SliderScale;

// clang-format off
constexpr std::array<ParamSpec, kParamCount> kTable{{
    // ---- environment, well and drill string
    {P::g, "g", "m/s^2", "Gravity", "Gravitational acceleration (standard).", 9.81, 9.7, 9.9},
    {P::D_sea, "D_sea", "m", "Sea depth", "Water depth = length of the upper drill-string section (rig floor to sea bed). Paper Sec. 5.", 1200, 50, 3000, K::kReal, G::kModel, S::kLog},
    {P::D_drill, "D_drill", "m", "Drilled depth", "Length drilled below the sea bed = lower section (pipe, HWDP, collars). Paper Sec. 5.", 1500, 300, 6000, K::kReal, G::kModel, S::kLog},
    {P::B, "B", "-", "Buoyancy factor", "Buoyancy factor of steel in mud, 1 - rho_mud/rho_steel (Table A1).", 0.777, 0.5, 1.0},
    {P::rho_steel, "rho_steel", "kg/m^3", "Steel density", "Density of the drill-string steel.", 7850, 7000, 8500},
    {P::rho_mud, "rho_mud", "kg/m^3", "Mud density", "Drilling-mud density; derived (1 - B) * rho_steel unless set.", 0, 0, 3000, K::kReal, G::kModel, S::kLinear, true},
    {P::EA_string, "EA_string", "N", "String axial stiffness EA", "Axial stiffness of the drill string, calibrated to Table A1 (2.73e9 N).", 2.73e9, 1e8, 1e11, K::kReal, G::kModel, S::kLog},
    {P::mu_dp, "mu_dp", "kg/m", "Drill-pipe mass per metre", "5-1/2\" drill pipe with tool joints.", 36.0, 5, 200},
    {P::do_dp, "do_dp", "m", "Drill-pipe outer diameter", "Used for mud drag only (paper Sec. 2).", 0.140, 0.05, 0.4},
    {P::di_dp, "di_dp", "m", "Drill-pipe inner diameter", "Used for the internal mud column only.", 0.100, 0.02, 0.35},
    {P::L_hw, "L_hw", "m", "HWDP length", "Heavy-weight drill pipe length (15 joints 5-1/2\").", 140, 0, 1000},
    {P::mu_hw, "mu_hw", "kg/m", "HWDP mass per metre", "Heavy-weight drill pipe, 57 lb/ft.", 85.0, 5, 300},
    {P::do_hw, "do_hw", "m", "HWDP outer diameter", "", 0.140, 0.05, 0.4},
    {P::di_hw, "di_hw", "m", "HWDP inner diameter", "", 0.0857, 0.02, 0.35},
    {P::L_dc, "L_dc", "m", "Drill-collar length", "Drill collars at the bottom of the BHA (~10 joints 8\").", 90, 0, 1000},
    {P::mu_dc, "mu_dc", "kg/m", "Drill-collar mass per metre", "8\" x 2-13/16\" collars.", 223, 5, 1000},
    {P::do_dc, "do_dc", "m", "Drill-collar outer diameter", "", 0.2032, 0.05, 0.5},
    {P::di_dc, "di_dc", "m", "Drill-collar inner diameter", "", 0.0714, 0.02, 0.35},
    {P::C_in, "C_in", "-", "Internal mud share", "Share of the internal mud column that moves with the pipe.", 1.0, 0, 1},
    {P::Cf_drag, "Cf_drag", "-", "Skin-friction coefficient", "Effective axial skin-friction coefficient of the mud drag.", 0.01, 0, 0.1},
    {P::c_mud, "c_mud", "N*s/m^2", "Linear mud damping per metre", "Addition D3: linear mud/structural damping per metre of string (c3 = c_mud*D_sea, c4 = c_mud*D_drill).", 10.0, 0, 1000},
    // ---- depth-dependent quantities (derivable: unset = computed)
    {P::k3, "k3", "N/m", "Upper-section stiffness", "EA / D_sea unless set.", 0, 1e4, 1e10, K::kReal, G::kModel, S::kLog, true},
    {P::k4, "k4", "N/m", "Lower-section stiffness", "EA / D_drill unless set.", 0, 1e4, 1e10, K::kReal, G::kModel, S::kLog, true},
    {P::m3, "m3", "kg", "Upper-section steel mass", "mu_dp * D_sea unless set.", 0, 1, 1e7, K::kReal, G::kModel, S::kLog, true},
    {P::m4, "m4", "kg", "Lower-section steel mass", "Pipe + HWDP + collars unless set.", 0, 1, 1e7, K::kReal, G::kModel, S::kLog, true},
    {P::m5, "m5", "kg", "Upper internal-mud mass", "C_in * rho_mud * A(di_dp) * D_sea unless set.", 0, 0, 1e7, K::kReal, G::kModel, S::kLinear, true},
    {P::m6, "m6", "kg", "Lower internal-mud mass", "Internal mud of the drilled section unless set.", 0, 0, 1e7, K::kReal, G::kModel, S::kLinear, true},
    {P::F4, "F4", "N*s^2/m^2", "Upper quadratic drag", "1/2 rho_mud Cf pi do D_sea unless set.", 0, 0, 1e7, K::kReal, G::kModel, S::kLinear, true},
    {P::F5, "F5", "N*s^2/m^2", "Lower quadratic drag", "Quadratic skin-friction drag of the drilled section unless set.", 0, 0, 1e7, K::kReal, G::kModel, S::kLinear, true},
    {P::c3, "c3", "N*s/m", "Upper linear damping", "c_mud * D_sea unless set.", 0, 0, 1e8, K::kReal, G::kModel, S::kLinear, true},
    {P::c4, "c4", "N*s/m", "Lower linear damping", "c_mud * D_drill unless set.", 0, 0, 1e8, K::kReal, G::kModel, S::kLinear, true},
    // ---- compensator, rope, block
    {P::A1, "A1", "m^2", "Compensator piston area", "Total effective area of both compensator cylinders (Table A1).", 0.31, 0.01, 2.0},
    {P::V0, "V0", "m^3", "Air volume at mid-stroke", "Gas volume of cylinders plus air bank at mid-stroke; sets the air-spring stiffness.", 12.5, 0.5, 100, K::kReal, G::kModel, S::kLog, false, 1.0, 100.0, 2},
    {P::kappa, "kappa", "-", "Polytropic exponent", "Polytropic exponent of the compensator gas (Table A1).", 1.33, 1.0, 1.67},
    {P::m1, "m1", "kg", "Compensator moving mass", "Crown block cluster, piston rods, yoke.", 25000, 100, 2e5},
    {P::F1, "F1", "N", "Compensator seal friction", "Coulomb friction of the compensator seals.", 15000, 0, 2e5, K::kReal, G::kModel, S::kLinear, false, 0.0, 60000, 1},
    {P::c1, "c1", "N*s/m", "Air-line viscous friction", "Addition D1: HP air flow through the stand pipe to the air bank.", 25000, 0, 1e7, K::kReal, G::kModel, S::kLinear, false, 0.0, 200000, 1},
    {P::stroke_max, "stroke_max", "m", "Compensator stroke", "Full stroke; warning when |x7 - x1| exceeds half of it.", 7.6, 0.5, 20},
    {P::capacity, "capacity", "N", "Compensator capacity", "Rated load (450 t); warning when p0*A1 exceeds it.", 4.41e6, 1e5, 1e8},
    {P::k2, "k2", "N/m", "Wire-rope stiffness", "Stiffness of the drill line between crown and travelling block (Table A1).", 3.0e6, 1e4, 1e9, K::kReal, G::kModel, S::kLog},
    {P::c2, "c2", "N*s/m", "Wire-rope damping", "Addition D2: internal damping of the wire rope.", 30000, 0, 1e7},
    {P::m2, "m2", "kg", "Travelling-block mass", "Travelling block, hook, top drive, guide dolly.", 40000, 100, 2e5},
    {P::F3, "F3", "N", "Block guide friction", "Guide-dolly rolling friction against the derrick.", 1000, 0, 1e5},
    {P::p0, "p0", "Pa", "Air pressure at mid-stroke", "Derived by static balancing unless set.", 0, 1e4, 1e8, K::kReal, G::kModel, S::kLinear, true},
    // ---- active subsystem
    {P::active_on, "active_on", "-", "Active compensation", "1 = active (actuator driven by feed-forward), 0 = passive (actuator bypassed).", 1, 0, 1, K::kBool},
    {P::kh, "kh", "N/m", "Hydraulic linkage stiffness", "Actuator oil-column stiffness; Table A1 read as kN/m (correction T8).", 1.5e7, 1e3, 1e10, K::kReal, G::kModel, S::kLog, false, 10000, 1e+09, 0},
    {P::ms, "ms", "-", "Swash-loop inertia", "Normalised swash-plate inertia.", 1, 1e-3, 1e3},
    {P::frs, "frs", "1/s", "Swash-loop friction", "omega_f + omega_w of the swash loop.", 50.016667, 1e-3, 1e4},
    {P::ks1, "ks1", "1/s", "Swash-loop gain ks1", "= frs.", 50.016667, 1e-3, 1e4},
    {P::ks2, "ks2", "-", "Feed-forward gain ks2", "Proportional heave gain (negative: the actuator opposes heave); set by the feed-forward design rule (Retune).", -0.9987735797, -10, 10, K::kReal, G::kModel, S::kLinear, false, -1.5, -0.5, 4},
    {P::ks3, "ks3", "s", "Feed-forward lead ks3", "Derivative (phase-advance) time; set by the feed-forward design rule (Retune).", 0.0606288004, -5, 5, K::kReal, G::kModel, S::kLinear, false, -0.2, 0.2, 4},
    {P::ks4, "ks4", "1/s", "Washout gain ks4", "omega_f*omega_w/ks1.", 0.016661113, 0, 10},
    {P::mp, "mp", "-", "Pump inertia", "Normalised pump/actuator inertia.", 1, 1e-3, 1e3},
    {P::kp1, "kp1", "1/s^2", "Pump gain", "Unit static gain with kp2.", 625, 1e-3, 1e6},
    {P::kp2, "kp2", "1/s^2", "Pump stiffness", "omega_p^2, omega_p = 25 rad/s.", 625, 1e-3, 1e6},
    {P::frp, "frp", "1/m", "Pump quadratic loss", "Turbulent line loss of the pump/actuator (correction T10).", 25, 0, 1e4},
    {P::tau_d, "tau_d", "s", "Hydraulic transport delay", "Addition D5: swash-to-pump line delay, 2nd-order Pade; 0 (off) or 0.01-0.15 s.", 0.07, 0, 0.15, K::kReal, G::kModel, S::kLinear, false, 0.01, 0.15, 0},
    {P::ff_autotune, "ff_autotune", "-", "Feed-forward autotune", "1 = replace ks2, ks3 by the feed-forward design rule (ff_design) on every parameter change.", 0, 0, 1, K::kBool},
    {P::ff_design, "ff_design", "-", "Feed-forward design", "Rule ff_autotune and Retune use: \"single\" = exact at 2 pi/heave_T; \"spectrum\" = least spectrum-weighted rod-end motion over the JONSWAP sea (regular sea: as single).", 0, 0, 1, K::kChoice},
    {P::stroke_hold, "stroke_hold", "m", "Stroke held by the active system", "Compensator stroke from mid-stroke (positive = compensator up, relative to the vessel) that the active system's washout returns to. The driller's console sets it when it switches the active system on, to the stroke the passive compensator stands at, so the bit load stays where it was set.", 0, -4, 4, K::kReal, G::kModel, S::kLinear, false, -1.0, 1.0, 3},
    // ---- heave-sensor faults: what the feed-forward measures, not what the vessel does
    {P::sensor_gain, "sensor_gain", "-", "Heave sensor gain", "Scale error of the heave sensor feeding the feed-forward: measured rate and acceleration = gain x true (1 = healthy, 0 = dead sensor). The vessel still heaves.", 1, 0, 2, K::kReal, G::kModel, S::kLinear, false, 0.0, 1.5, 2},
    {P::sensor_bias, "sensor_bias", "m/s", "Heave sensor rate bias", "Offset of the measured heave rate fed forward (m/s; a position offset would not reach the feed-forward, which uses rate and acceleration only).", 0, -0.5, 0.5, K::kReal, G::kModel, S::kLinear, false, -0.05, 0.05, 3},
    {P::sensor_hold, "sensor_hold", "-", "Heave sensor dropout", "1 = the measurement holds its last value: its rate and acceleration are zero, so the feed-forward sees no heave (the swash integrator keeps its value and the washout drains it).", 0, 0, 1, K::kBool},
    // ---- formation, bit weight, impedance sub
    {P::k6, "k6", "N/m", "Formation stiffness", "Bit-rock contact stiffness: soft 3.6e5, medium/hard 1.2e6, very hard 3.6e6 (paper Sec. 4).", 1.2e6, 1e4, 1e9, K::kReal, G::kModel, S::kLog, false, 100000, 1e+07, 0},
    {P::c6, "c6", "N*s/m", "Formation damping", "Addition D4: bit-rock damping, acts only in contact.", 1.0e5, 0, 1e7, K::kReal, G::kModel, S::kLinear, false, 0.0, 500000, 1},
    {P::W_bit, "W_bit", "N", "Weight on bit setpoint", "Static bit load the string is balanced for (paper Sec. 5).", 60000, 1000, 1e6, K::kReal, G::kModel, S::kLinear, false, 5000.0, 300000, 1},
    {P::y_ref_offset, "y_ref_offset", "m", "Formation trim", "Added to the balanced formation level (positive = surface higher = more bit weight).", 0, -1, 1, K::kReal, G::kModel, S::kLinear, false, -0.05, 0.05, 4},
    {P::sub_on, "sub_on", "-", "Impedance sub fitted", "1 = gas-spring impedance sub between string and bit (paper Sec. 7).", 0, 0, 1, K::kBool},
    {P::k_bs, "k_bs", "N/m", "Sub spring stiffness", "Gas-spring stiffness of the impedance sub (paper Sec. 7).", 3.0e4, 1e2, 1e8, K::kReal, G::kModel, S::kLog, false, 3000.0, 300000, 1},
    {P::F_bs, "F_bs", "N*s/m", "Sub seal damping", "Viscous seal friction of the sub (paper: 4.5 kN s/m).", 4500, 0, 1e7, K::kReal, G::kModel, S::kLinear, false, 0.0, 50000, 2},
    {P::m_bs, "m_bs", "kg", "Sub and bit mass", "Moving part of the sub plus the drill bit (paper Sec. 7).", 1200, 10, 1e5, K::kReal, G::kModel, S::kLinear, false, 100.0, 5000.0, 0},
    {P::F_pre, "F_pre", "N", "Sub precharge", "Gas precharge force of the sub at mid-stroke (addition D6).", 15000, 0, 1e6, K::kReal, G::kModel, S::kLinear, false, 0.0, 60000, 1},
    {P::linear_seal, "linear_seal", "-", "Linear seal friction", "1 = replace seal Coulomb friction by the energy-equivalent viscous one.", 0, 0, 1, K::kBool},
    // ---- heave input
    {P::heave_type, "heave_type", "-", "Heave type", "\"regular\" (single sinusoid), \"jonswap\" (irregular sea) or \"file\" (measured heave from heave_file).", 0, 0, 2, K::kChoice, G::kHeave},
    {P::vessel, "vessel", "-", "Vessel", "Heave RAO between the waves and the heave: \"none\" (the wave is the heave), the built-in \"semisub\" or \"drillship\", or \"file\" (the table in vessel_rao). Each lane has its own vessel on the shared sea.", 0, 0, 3, K::kChoice, G::kHeave},
    {P::heave_amp, "heave_amp", "m", "Wave amplitude", "Regular-wave amplitude (half the double amplitude); the heave amplitude itself with vessel = none.", 0.6, 0, 5, K::kReal, G::kHeave, S::kLinear, false, 0.0, 3.0, 3},
    {P::heave_T, "heave_T", "s", "Heave period", "Regular-wave period.", 10, 3, 30, K::kReal, G::kHeave, S::kLinear, false, 3.0, 30.0, 2},
    {P::heave_ramp, "heave_ramp", "s", "Heave ramp-in", "C2 smootherstep ramp-in duration (addition D7).", 30, 0, 600, K::kReal, G::kHeave},
    {P::Hs, "Hs", "m", "Significant heave", "JONSWAP significant wave height; the significant double amplitude of heave with vessel = none.", 1.2, 0, 10, K::kReal, G::kHeave, S::kLinear, false, 0.0, 8.0, 2},
    {P::Tp, "Tp", "s", "Peak period", "JONSWAP peak period.", 10, 3, 30, K::kReal, G::kHeave, S::kLinear, false, 3.0, 30.0, 2},
    {P::gamma, "gamma", "-", "Peak enhancement", "JONSWAP peak-enhancement factor.", 3.3, 1, 10, K::kReal, G::kHeave, S::kLinear, false, 1.0, 10.0, 2},
    {P::n_comp, "n_comp", "-", "Wave components", "Number of JONSWAP frequency bins.", 200, 1, 5000, K::kInt, G::kHeave},
    {P::w_min, "w_min", "rad/s", "Lowest wave frequency", "Lower end of the JONSWAP band.", 0.25, 0.01, 10, K::kReal, G::kHeave},
    {P::w_max, "w_max", "rad/s", "Highest wave frequency", "Upper end of the JONSWAP band.", 2.0, 0.02, 20, K::kReal, G::kHeave},
    {P::seed, "seed", "-", "Phase seed", "SplitMix64 seed of the JONSWAP phases (same seed, same sea).", 1, 0, 9007199254740991.0, K::kInt, G::kHeave, S::kLinear, false, 0.0, 2e+09, 0},
    // ---- numerics and metrics
    {P::v_eps, "v_eps", "m/s", "Friction regularisation", "tanh(v/v_eps) Coulomb regularisation (addition D8; 1e-3 for check runs).", 1.0e-3, 1e-6, 0.1, K::kReal, G::kSolver, S::kLog},
    {P::rtol, "rtol", "-", "Relative tolerance", "CVODE relative tolerance.", 1e-8, 1e-12, 1e-3, K::kReal, G::kSolver, S::kLog},
    {P::atol, "atol", "-", "Absolute tolerance", "CVODE scalar absolute tolerance (SI units).", 1e-9, 1e-14, 1e-3, K::kReal, G::kSolver, S::kLog},
    {P::max_step, "max_step", "s", "Maximum step", "CVODE maximum step size.", 0.05, 1e-6, 1.0, K::kReal, G::kSolver, S::kLog},
    {P::dt_out, "dt_out", "s", "Output interval", "Output sampling interval (200 Hz).", 0.005, 1e-4, 1.0, K::kReal, G::kSolver, S::kLog},
    {P::t_win0, "t_win0", "s", "Metric window start", "Start of the metric window (end is t_end).", 100, 0, 1e6, K::kReal, G::kMetrics},
    {P::f_hf, "f_hf", "Hz", "HF cut-off", "Cut-off of the high-frequency RMS metrics.", 1.0, 0.01, 50, K::kReal, G::kMetrics},
    {P::t_end, "t_end", "s", "Simulated time", "End of the run.", 300, 0.01, 1e6, K::kReal, G::kRun},
}};
// clang-format on

constexpr bool tableInOrder() {
    for (std::size_t i = 0; i < kTable.size(); ++i)
        if (static_cast<std::size_t>(kTable[i].id) != i) return false;
    return true;
}
static_assert(tableInOrder(), "kTable must list parameters in P order");

constexpr std::array<std::string_view, 3> kHeaveChoices{"regular", "jonswap", "file"};
constexpr std::array<std::string_view, 4> kVesselChoices{"none", "semisub", "drillship", "file"};

constexpr std::array<PathParamSpec, 2> kPathTable{{
    {"vessel_rao", "vessel = file",
     "CSV heave RAO table: period_s (or frequency_hz, frequency_rad_s), amplitude_m_per_m, "
     "phase_deg (a phase lead); '#' lines are comments."},
    {"heave_file", "heave_type = file",
     "CSV measured heave: t_s, heave_m, optionally velocity_m_s, acceleration_m_s2; run time 0 "
     "is the first row."},
}};
constexpr std::array<std::string_view, 2> kFfDesignChoices{"single", "spectrum"};

}  // namespace

std::span<const ParamSpec> paramTable() { return kTable; }
const ParamSpec& paramSpec(P id) { return kTable[static_cast<std::size_t>(id)]; }

const ParamSpec* findParam(std::string_view key) {
    for (const auto& s : kTable)
        if (s.key == key) return &s;
    return nullptr;
}

std::span<const std::string_view> paramChoices(P id) {
    if (id == P::heave_type) return kHeaveChoices;
    if (id == P::vessel) return kVesselChoices;
    if (id == P::ff_design) return kFfDesignChoices;
    return {};
}

std::span<const PathParamSpec> pathParamTable() { return kPathTable; }

const PathParamSpec* findPathParam(std::string_view key) {
    for (const auto& s : kPathTable)
        if (s.key == key) return &s;
    return nullptr;
}

std::string choicesText(P id) {
    const auto choices = paramChoices(id);
    std::string out;
    for (std::size_t i = 0; i < choices.size(); ++i) {
        if (i > 0) out += i + 1 == choices.size() ? " or " : ", ";
        out += '"';
        out += choices[i];
        out += '"';
    }
    return out;
}

std::string_view groupName(ParamGroup group) {
    switch (group) {
        case ParamGroup::kModel: return "model";
        case ParamGroup::kHeave: return "heave";
        case ParamGroup::kSolver: return "solver";
        case ParamGroup::kMetrics: return "metrics";
        case ParamGroup::kRun: return "run";
    }
    return "?";
}

std::string formatValue(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

void checkParamValue(const ParamSpec& spec, double v) {
    const std::string key(spec.key);
    if (!std::isfinite(v))
        throw std::invalid_argument("parameter '" + key + "': value " + formatValue(v) +
                                    " is not a finite number");
    if (v < spec.min || v > spec.max) {
        std::string range("[");  // built by appending: GCC 12 -Wrestrict false positive on "x" + str
        range += formatValue(spec.min);
        range += ", ";
        range += formatValue(spec.max);
        range += "]";
        if (spec.kind == ParamKind::kBool) range = "0 or 1 (false/true)";
        if (spec.kind == ParamKind::kChoice) range = choicesText(spec.id);
        throw std::invalid_argument("parameter '" + key + "' = " + formatValue(v) +
                                    " is outside the allowed range " + range +
                                    (spec.unit == "-" ? "" : " " + std::string(spec.unit)));
    }
    if ((spec.kind == ParamKind::kInt || spec.kind == ParamKind::kBool ||
         spec.kind == ParamKind::kChoice) &&
        v != std::floor(v))
        throw std::invalid_argument("parameter '" + key + "' = " + formatValue(v) +
                                    " must be a whole number");
}

Params::Params() {
    for (const auto& s : kTable) {
        values_[idx(s.id)] = s.derivable ? 0.0 : s.def;
        isSet_[idx(s.id)] = !s.derivable;
    }
}

void Params::set(P id, double v) {
    checkParamValue(paramSpec(id), v);
    setRaw(id, v);
}

void Params::set(std::string_view key, double v) {
    const ParamSpec* s = findParam(key);
    if (s == nullptr)
        throw std::invalid_argument("unknown parameter '" +
                                    shortenForMessage(key, kMessageFieldChars) + "'");
    set(s->id, v);
}

void Params::unset(P id) {
    if (!paramSpec(id).derivable)
        throw std::invalid_argument("parameter '" + std::string(paramSpec(id).key) +
                                    "' is not a derived quantity and cannot be null");
    values_[idx(id)] = 0.0;
    isSet_[idx(id)] = false;
}

void Params::setPath(std::string_view key, const std::filesystem::path& path) {
    const bool rao = key == "vessel_rao";
    if (!rao && key != "heave_file")
        throw std::invalid_argument("unknown file parameter '" +
                                    shortenForMessage(key, kMessageFieldChars) + "'");
    std::string abs;
    if (!path.empty()) abs = std::filesystem::absolute(path).lexically_normal().string();
    if (rao) {
        vesselRao_ = abs.empty() ? nullptr : std::make_shared<const VesselRao>(loadVesselRao(abs));
        vesselRaoPath_ = abs;
    } else {
        heaveRecord_ =
            abs.empty() ? nullptr : std::make_shared<const HeaveRecord>(loadHeaveRecord(abs));
        heaveFilePath_ = abs;
    }
}

const std::string& Params::path(std::string_view key) const {
    return key == "vessel_rao" ? vesselRaoPath_ : heaveFilePath_;
}

const VesselRao* Params::vesselRao() const {
    switch (vessel()) {
        case Vessel::kNone: return nullptr;
        case Vessel::kFile: return vesselRao_.get();
        default: return &builtInVessel(kVesselChoices[static_cast<std::size_t>(vessel())]);
    }
}

void Params::copyHeaveFileOf(const Params& o) {
    heaveFilePath_ = o.heaveFilePath_;
    heaveRecord_ = o.heaveRecord_;
}

namespace {
template <class T>
bool sameContent(const std::shared_ptr<const T>& a, const std::shared_ptr<const T>& b) {
    return a == b || (a && b && *a == *b);
}
}  // namespace

bool Params::operator==(const Params& o) const {
    return values_ == o.values_ && isSet_ == o.isSet_ && vesselRaoPath_ == o.vesselRaoPath_ &&
           heaveFilePath_ == o.heaveFilePath_ && sameContent(vesselRao_, o.vesselRao_) &&
           sameContent(heaveRecord_, o.heaveRecord_);
}

void Params::setFromString(std::string_view key, std::string_view text) {
    if (findPathParam(key) != nullptr) return setPath(key, std::filesystem::path(std::string(text)));
    const ParamSpec* s = findParam(key);
    if (s == nullptr)
        throw std::invalid_argument("unknown parameter '" +
                                    shortenForMessage(key, kMessageFieldChars) +
                                    "' (heavelab-cli params lists them)");
    const std::string t(text);
    if (t == "null" || t == "derived") {
        unset(s->id);  // refuses keys that are not derivable
        return;
    }
    if (s->kind == ParamKind::kBool) {
        if (t == "true" || t == "on" || t == "yes") return set(s->id, 1.0);
        if (t == "false" || t == "off" || t == "no") return set(s->id, 0.0);
    }
    if (s->kind == ParamKind::kChoice) {
        const auto choices = paramChoices(s->id);
        for (std::size_t i = 0; i < choices.size(); ++i)
            if (choices[i] == t) return set(s->id, static_cast<double>(i));
        throw std::invalid_argument("parameter '" + std::string(key) + "' = '" +
                                    shortenForMessage(t, kMessageFieldChars) + "' is not one of " +
                                    choicesText(s->id));
    }
    double v = 0;
    const char* b = t.data();
    const char* e = t.data() + t.size();
    auto r = std::from_chars(b, e, v);
    if (t.empty() || r.ec != std::errc() || r.ptr != e)
        throw std::invalid_argument("parameter '" + std::string(key) + "': '" +
                                    shortenForMessage(t, kMessageFieldChars) +
                                    "' is not a number (unit " + std::string(s->unit) + ")");
    set(s->id, v);
}

void Params::validate() const {
    for (const auto& s : kTable)
        if (isSet(s.id)) checkParamValue(s, (*this)[s.id]);
    const double tau = (*this)[P::tau_d];
    if (tau > 0.0 && tau < 0.01)
        throw std::invalid_argument("parameter 'tau_d' = " + formatValue(tau) +
                                    " must be 0 (no delay) or within [0.01, 0.15] s");
    if ((*this)[P::dt_out] > (*this)[P::t_end])
        throw std::invalid_argument("parameter 'dt_out' = " + formatValue((*this)[P::dt_out]) +
                                    " s must not exceed t_end = " + formatValue((*this)[P::t_end]) +
                                    " s");
    if ((*this)[P::w_max] <= (*this)[P::w_min])
        throw std::invalid_argument("parameter 'w_max' = " + formatValue((*this)[P::w_max]) +
                                    " rad/s must be greater than w_min = " +
                                    formatValue((*this)[P::w_min]) + " rad/s");
    if ((*this)[P::di_dp] >= (*this)[P::do_dp] || (*this)[P::di_hw] >= (*this)[P::do_hw] ||
        (*this)[P::di_dc] >= (*this)[P::do_dc])
        throw std::invalid_argument(
            "pipe inner diameters (di_dp, di_hw, di_dc) must be smaller than the outer ones");
    if (vessel() == Vessel::kFile && !vesselRao_)
        throw std::invalid_argument(
            "parameter 'vessel' = file needs 'vessel_rao', the RAO table's CSV file");
    if (heaveType() == HeaveType::kFile) {
        if (!heaveRecord_)
            throw std::invalid_argument(
                "parameter 'heave_type' = file needs 'heave_file', the measured heave's CSV file");
        if (vessel() != Vessel::kNone)
            throw std::invalid_argument(
                "parameter 'vessel' must be none with heave_type = file: a measured heave is "
                "already the vessel's motion");
        if ((*this)[P::t_end] > heaveRecord_->duration())
            throw std::invalid_argument(
                "parameter 't_end' = " + formatValue((*this)[P::t_end]) +
                " s is beyond the heave file's last time, " +
                formatValue(heaveRecord_->duration()) + " s after its first row (" +
                shortenForMessage(heaveFilePath_, kMessageFieldChars) + ")");
    }
}

}  // namespace heavelab
