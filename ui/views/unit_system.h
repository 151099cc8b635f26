// Unit systems for what the window shows: SI (kN, m, MPa), metric drilling (t for loads, m, bar)
// and oilfield (klbf, ft, psi). The model, files, JSON keys and the CLI stay SI; only the numbers
// people read convert, through one table keyed by physical quantity.
//   shown = SI / siPerUnit,  SI = shown * siPerUnit  (no unit here has an offset)
// Exact factors (NIST SP 811, appendix B): ft = 0.3048 m, in = 0.0254 m, lb = 0.45359237 kg,
// lbf = lb * 9.80665 m/s^2 = 4.4482216152605 N, psi = lbf/in^2 = 6894.757293168361 Pa, US gallon =
// 3.785411784e-3 m^3, bar = 1e5 Pa, t (tonne-force, a load) = 1000 kg * 9.80665 m/s^2 = 9.80665 kN.
// Thread: pure functions, any thread.
#pragma once

#include <QString>

#include <array>
#include <optional>
#include <string_view>

namespace heavelab::ui {

enum class UnitSystem { kSi, kMetric, kOilfield };
inline constexpr std::array<UnitSystem, 3> kUnitSystems{UnitSystem::kSi, UnitSystem::kMetric, UnitSystem::kOilfield};

QString unitSystemKey(UnitSystem u);   // "si", "metric", "oilfield" (settings, --units)
QString unitSystemName(UnitSystem u);  // "Oilfield (klbf, ft, psi)"
std::optional<UnitSystem> parseUnitSystem(QStringView key);

// Physical quantities of every signal, parameter and metric shown.
enum class Quantity {
    kNone,              // dimensionless
    kLength,            // m
    kVelocity,          // m/s
    kAcceleration,      // m/s^2
    kForce,             // N
    kPressure,          // Pa
    kStiffness,         // N/m
    kDamping,           // N*s/m
    kDampingPerLength,  // N*s/m^2
    kQuadraticDrag,     // N*s^2/m^2
    kMass,              // kg
    kMassPerLength,     // kg/m
    kDensity,           // kg/m^3
    kArea,              // m^2
    kVolume,            // m^3
    kPerLength,         // 1/m
    kTime,              // s
    kFrequency,         // Hz
    kAngularFrequency,  // rad/s
    kRate,              // 1/s
    kRateSquared,       // 1/s^2
    kCount
};
inline constexpr std::size_t kQuantityCount = static_cast<std::size_t>(Quantity::kCount);

QString quantityName(Quantity q);  // "Force", "Position", ...
// The quantity of an SI unit as the model's tables spell it ("N*s/m"); nullopt if none matches.
std::optional<Quantity> quantityOfSiUnit(std::string_view siUnit);

struct UnitScale {
    QString unit;          // "klbf", "" for dimensionless
    double siPerUnit = 1;  // one shown unit in SI
    int decimals = 3;      // read-out decimals
    double toShown(double si) const { return si / siPerUnit; }
    double toSi(double shown) const { return shown * siPerUnit; }
};

// Fine: the small-motion scale of lengths (mm, in) and times (ms); other quantities ignore it.
UnitScale unitScale(UnitSystem u, Quantity q, bool fine = false);
// Decimals that keep, in scale `to`, at least the resolution `decimals` gives in scale `from`.
int decimalsIn(const UnitScale& from, const UnitScale& to, int decimals);

// A run metric named with its unit as the last part ("bit_pp_kN", "sub_z_pp_mm", "stroke_pp_m").
struct MetricUnit {
    Quantity quantity = Quantity::kNone;
    bool fine = false;
    double siPerMetricUnit = 1;  // kN -> 1000
};
std::optional<MetricUnit> metricUnit(std::string_view metric);

// The unit system the window shows (process-wide; SI until set). Any thread may read it.
UnitSystem currentUnitSystem();
void setCurrentUnitSystem(UnitSystem u);
// Scale of q in the current system; a shown metric value and its unit in the current system.
UnitScale shownScale(Quantity q, bool fine = false);
struct ShownMetric {
    double value;
    QString unit;
    int decimals;
};
// The metric's value in the current system; metrics without a converting unit ("liftoffs",
// "off_bottom_frac") pass through with an empty unit and the given decimals.
ShownMetric shownMetric(std::string_view metric, double value, int siDecimals = 3);

}  // namespace heavelab::ui
