// HeaveLab model parameters: the single parameter table (docs/parameters.md is generated from it).
//
// Every model input is one entry of kParamTable: JSON key, unit, description,
// default, allowed range, kind and slider scale. The table drives validation, scenario files,
// `heavelab-cli --set key=value`, `heavelab-cli params` and the GUI sliders, so a new parameter
// is added in exactly one place. All values are SI (m, s, kg, N, Pa).
//
// Derived quantities (depth formulas, balance: k3, k4, m3..m6, F4, F5, c3, c4, rho_mud, p0) are
// "derivable": unset (JSON null) means "compute from the formulas", a number overrides them.
#pragma once

#include <array>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace heavelab {

enum class ParamKind { kReal, kInt, kBool, kChoice };
enum class SliderScale { kLinear, kLog };
// Scenario-file section a key lives in.
enum class ParamGroup { kModel, kHeave, kSolver, kMetrics, kRun };

// Index of every parameter in the table. Order matches kParamTable.
enum class P : int {
    // environment, well and drill string
    g, D_sea, D_drill, B, rho_steel, rho_mud, EA_string, mu_dp, do_dp, di_dp,
    L_hw, mu_hw, do_hw, di_hw, L_dc, mu_dc, do_dc, di_dc, C_in, Cf_drag, c_mud,
    // depth-dependent (derivable)
    k3, k4, m3, m4, m5, m6, F4, F5, c3, c4,
    // compensator, rope, block
    A1, V0, kappa, m1, F1, c1, stroke_max, capacity, k2, c2, m2, F3, p0,
    // active subsystem
    active_on, kh, ms, frs, ks1, ks2, ks3, ks4, mp, kp1, kp2, frp, tau_d, ff_autotune, ff_design, stroke_hold,
    // heave-sensor faults of the feed-forward
    sensor_gain, sensor_bias, sensor_hold,
    // formation, bit weight, impedance sub
    k6, c6, W_bit, y_ref_offset, sub_on, k_bs, F_bs, m_bs, F_pre, linear_seal,
    // heave input
    heave_type, vessel, heave_amp, heave_T, heave_ramp, Hs, Tp, gamma, n_comp, w_min, w_max, seed,
    // numerics and metrics
    v_eps, rtol, atol, max_step, dt_out, t_win0, f_hf, t_end,
    kCount
};
inline constexpr std::size_t kParamCount = static_cast<std::size_t>(P::kCount);

struct ParamSpec {
    P id;
    std::string_view key;    // JSON / CLI key
    std::string_view unit;   // SI unit, "-" for dimensionless
    std::string_view label;  // short human label (GUI)
    std::string_view doc;    // what it is physically, and its source
    double def;              // default (ignored for derivable keys: default is "derived")
    double min;              // allowed range, inclusive
    double max;
    ParamKind kind = ParamKind::kReal;
    ParamGroup group = ParamGroup::kModel;
    SliderScale scale = SliderScale::kLinear;
    bool derivable = false;  // may be left unset (null) = computed (depth formulas, static balance)
    // GUI slider: the useful part of the allowed range (both 0 = [min, max]) and the decimals
    // shown in the GUI's display unit (-1 = automatic)
    double sliderMin = 0;
    double sliderMax = 0;
    int displayDecimals = -1;
};

// The table, in P order. Defined in params.cpp.
std::span<const ParamSpec> paramTable();
const ParamSpec& paramSpec(P id);
// Look up a key; nullptr if unknown.
const ParamSpec* findParam(std::string_view key);
// Allowed choice names for kChoice keys (heave_type: "regular", "jonswap", "file"; vessel:
// "none", "semisub", "drillship", "file"; ff_design: "single", "spectrum"); the value is the
// index into this list.
std::span<const std::string_view> paramChoices(P id);
std::string_view groupName(ParamGroup group);

enum class HeaveType : int { kRegular = 0, kJonswap = 1, kFile = 2 };
// The vessel between the waves and the heave (vessel_rao.h): none = the wave input is the heave.
enum class Vessel : int { kNone = 0, kSemisub = 1, kDrillship = 2, kFile = 3 };

// The parameters that name a file rather than a number: scenario key (in the heave section),
// the choice that needs it, and what it holds. One table, read by the scenario reader and writer,
// `--set` and the docs.
struct PathParamSpec {
    std::string_view key;
    std::string_view neededBy;  // "vessel = file", "heave_type = file"
    std::string_view doc;
};
std::span<const PathParamSpec> pathParamTable();
const PathParamSpec* findPathParam(std::string_view key);

struct VesselRao;
struct HeaveRecord;
// Feed-forward design rule used by ff_autotune and "Retune" (feedforward.h).
enum class FeedForwardDesign : int { kSingle = 0, kSpectrum = 1 };
// "\"a\", \"b\" or \"c\"" for the choices of a kChoice key (messages).
std::string choicesText(P id);

// A complete, validated-on-entry set of parameter values. Cheap to copy (value type): it is what
// crosses the UI/worker thread boundary.
class Params {
public:
    Params();  // all defaults, derivable keys unset

    double operator[](P id) const { return values_[idx(id)]; }
    // Unchecked raw set (used by the parser after validation). Prefer set().
    void setRaw(P id, double v) { values_[idx(id)] = v; isSet_[idx(id)] = true; }
    // Validated set: throws std::invalid_argument naming key, value and allowed range.
    void set(P id, double v);
    void set(std::string_view key, double v);
    // Parse a CLI/GUI text value ("1.2e6", "true", "jonswap", "null" for derivable keys).
    void setFromString(std::string_view key, std::string_view text);
    // Derivable keys only: back to "computed".
    void unset(P id);
    bool isSet(P id) const { return isSet_[idx(id)]; }
    // Override value of a derivable key, if the user gave one.
    std::optional<double> overrideOf(P id) const {
        return isSet(id) ? std::optional<double>(values_[idx(id)]) : std::nullopt;
    }
    bool flag(P id) const { return values_[idx(id)] != 0.0; }
    HeaveType heaveType() const { return static_cast<HeaveType>(static_cast<int>((*this)[P::heave_type])); }
    Vessel vessel() const { return static_cast<Vessel>(static_cast<int>((*this)[P::vessel])); }
    FeedForwardDesign ffDesign() const {
        return static_cast<FeedForwardDesign>(static_cast<int>((*this)[P::ff_design]));
    }

    // The files of pathParamTable(): read now (a relative path is relative to the working
    // directory; callers resolve scenario-relative ones first) and kept as the absolute path and
    // the table read, shared read-only by every copy, so a run reproduces what was checked.
    // Throws std::invalid_argument with the file's one-line message; "" clears the key.
    void setPath(std::string_view key, const std::filesystem::path& path);
    // The absolute path set for a key of pathParamTable(), "" if none.
    const std::string& path(std::string_view key) const;
    // The RAO in use: nullptr for vessel = none, the shipped table of a built-in vessel, or the
    // vessel_rao file's table (nullptr while none is set).
    const VesselRao* vesselRao() const;
    // The heave_file's record, empty while none is set (shared: a cross-fade keeps the old one).
    const std::shared_ptr<const HeaveRecord>& heaveRecord() const { return heaveRecord_; }
    // Takes o's heave_file (the measured sea is lane A's in a comparison).
    void copyHeaveFileOf(const Params& o);

    // Whole-set checks that no single range can express (tau_d in (0, 0.01), dt_out > t_end, ...).
    // Throws std::invalid_argument.
    void validate() const;

    // The files compare by path and content.
    bool operator==(const Params& o) const;

private:
    static std::size_t idx(P id) { return static_cast<std::size_t>(id); }
    std::array<double, kParamCount> values_{};
    std::array<bool, kParamCount> isSet_{};
    std::string vesselRaoPath_, heaveFilePath_;
    std::shared_ptr<const VesselRao> vesselRao_;
    std::shared_ptr<const HeaveRecord> heaveRecord_;
};

// Range/NaN/type check of one value against its spec; throws std::invalid_argument with
// "key = value is outside the allowed range [min, max] unit" style messages.
void checkParamValue(const ParamSpec& spec, double v);
// Formats a value for messages and files (shortest round-trip representation).
std::string formatValue(double v);

}  // namespace heavelab
