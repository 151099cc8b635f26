#include "ui/views/unit_system.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace heavelab::ui {
namespace {

constexpr double kFt = 0.3048;                   // m
constexpr double kIn = 0.0254;                   // m
constexpr double kLb = 0.45359237;               // kg
constexpr double kLbf = 4.4482216152605;         // N
constexpr double kPsi = kLbf / (kIn * kIn);     // Pa, 6894.757293168361 (lbf/in^2 by definition)
constexpr double kUsGallon = 3.785411784e-3;     // m^3
constexpr double kTonneForce = 9.80665e3;        // N
constexpr double kBar = 1e5;                     // Pa

struct Cell {
    const char* unit;  // UTF-8
    double siPerUnit;
};

struct Row {
    Quantity q;
    const char* siName;   // the model tables' spelling of the SI unit
    const char* name;     // axis title
    int siDecimals;       // read-out decimals in the SI system
    std::array<Cell, 3> cell;  // SI, metric drilling, oilfield
};

// One row per quantity, in Quantity order; every system names its unit explicitly.
// clang-format off
const std::array<Row, kQuantityCount> kRows{{
    {Quantity::kNone, "-", "Value", 3, {{{"", 1}, {"", 1}, {"", 1}}}},
    {Quantity::kLength, "m", "Position", 4, {{{"m", 1}, {"m", 1}, {"ft", kFt}}}},
    {Quantity::kVelocity, "m/s", "Velocity", 4, {{{"m/s", 1}, {"m/s", 1}, {"ft/s", kFt}}}},
    {Quantity::kAcceleration, "m/s^2", "Acceleration", 3, {{{"m/s\u00b2", 1}, {"m/s\u00b2", 1}, {"ft/s\u00b2", kFt}}}},
    {Quantity::kForce, "N", "Force", 2, {{{"kN", 1e3}, {"t", kTonneForce}, {"klbf", 1e3 * kLbf}}}},
    {Quantity::kPressure, "Pa", "Pressure", 4, {{{"MPa", 1e6}, {"bar", kBar}, {"psi", kPsi}}}},
    {Quantity::kStiffness, "N/m", "Stiffness", 3, {{{"kN/m", 1e3}, {"t/m", kTonneForce}, {"klbf/ft", 1e3 * kLbf / kFt}}}},
    {Quantity::kDamping, "N*s/m", "Damping", 3,
     {{{"kN\u00b7s/m", 1e3}, {"t\u00b7s/m", kTonneForce}, {"klbf\u00b7s/ft", 1e3 * kLbf / kFt}}}},
    {Quantity::kDampingPerLength, "N*s/m^2", "Damping per length", 3,
     {{{"N\u00b7s/m\u00b2", 1}, {"N\u00b7s/m\u00b2", 1}, {"lbf\u00b7s/ft\u00b2", kLbf / (kFt * kFt)}}}},
    {Quantity::kQuadraticDrag, "N*s^2/m^2", "Quadratic drag", 3,
     {{{"N\u00b7s\u00b2/m\u00b2", 1}, {"N\u00b7s\u00b2/m\u00b2", 1}, {"lbf\u00b7s\u00b2/ft\u00b2", kLbf / (kFt * kFt)}}}},
    {Quantity::kMass, "kg", "Mass", 3, {{{"kg", 1}, {"t", 1e3}, {"lb", kLb}}}},
    {Quantity::kMassPerLength, "kg/m", "Mass per length", 3, {{{"kg/m", 1}, {"kg/m", 1}, {"lb/ft", kLb / kFt}}}},
    {Quantity::kDensity, "kg/m^3", "Density", 3, {{{"kg/m\u00b3", 1}, {"g/cm\u00b3", 1e3}, {"ppg", kLb / kUsGallon}}}},
    {Quantity::kArea, "m^2", "Area", 4, {{{"m\u00b2", 1}, {"m\u00b2", 1}, {"in\u00b2", kIn * kIn}}}},
    {Quantity::kVolume, "m^3", "Volume", 3, {{{"m\u00b3", 1}, {"m\u00b3", 1}, {"ft\u00b3", kFt * kFt * kFt}}}},
    {Quantity::kPerLength, "1/m", "Per length", 3, {{{"1/m", 1}, {"1/m", 1}, {"1/ft", 1 / kFt}}}},
    {Quantity::kTime, "s", "Time", 3, {{{"s", 1}, {"s", 1}, {"s", 1}}}},
    {Quantity::kFrequency, "Hz", "Frequency", 3, {{{"Hz", 1}, {"Hz", 1}, {"Hz", 1}}}},
    {Quantity::kAngularFrequency, "rad/s", "Angular frequency", 3, {{{"rad/s", 1}, {"rad/s", 1}, {"rad/s", 1}}}},
    {Quantity::kRate, "1/s", "Rate", 3, {{{"1/s", 1}, {"1/s", 1}, {"1/s", 1}}}},
    {Quantity::kRateSquared, "1/s^2", "Rate squared", 3, {{{"1/s\u00b2", 1}, {"1/s\u00b2", 1}, {"1/s\u00b2", 1}}}},
}};
// clang-format on

// The fine scales: small motion (mm, in) and short times (ms).
const std::array<Cell, 3> kFineLength{{{"mm", 1e-3}, {"mm", 1e-3}, {"in", kIn}}};
constexpr int kFineLengthDecimals = 2;
const std::array<Cell, 3> kFineTime{{{"ms", 1e-3}, {"ms", 1e-3}, {"ms", 1e-3}}};
constexpr int kFineTimeDecimals = 1;

const Row& row(Quantity q) {
    const Row& r = kRows[static_cast<std::size_t>(q)];
    if (r.q != q) qFatal("unit table: not in Quantity order");
    return r;
}

std::atomic<UnitSystem> gCurrent{UnitSystem::kSi};

}  // namespace

QString unitSystemKey(UnitSystem u) {
    switch (u) {
        case UnitSystem::kSi: return QStringLiteral("si");
        case UnitSystem::kMetric: return QStringLiteral("metric");
        case UnitSystem::kOilfield: return QStringLiteral("oilfield");
    }
    return {};
}

QString unitSystemName(UnitSystem u) {
    switch (u) {
        case UnitSystem::kSi: return QStringLiteral("SI (kN, m, MPa)");
        case UnitSystem::kMetric: return QStringLiteral("Metric drilling (t, m, bar)");
        case UnitSystem::kOilfield: return QStringLiteral("Oilfield (klbf, ft, psi)");
    }
    return {};
}

std::optional<UnitSystem> parseUnitSystem(QStringView key) {
    for (UnitSystem u : kUnitSystems)
        if (key.compare(unitSystemKey(u), Qt::CaseInsensitive) == 0) return u;
    return std::nullopt;
}

QString quantityName(Quantity q) { return QString::fromUtf8(row(q).name); }

std::optional<Quantity> quantityOfSiUnit(std::string_view siUnit) {
    for (const Row& r : kRows)
        if (siUnit == r.siName) return r.q;
    return std::nullopt;
}

UnitScale unitScale(UnitSystem u, Quantity q, bool fine) {
    const auto i = static_cast<std::size_t>(u);
    const Row& r = row(q);
    const UnitScale si{QString::fromUtf8(r.cell[0].unit), r.cell[0].siPerUnit, r.siDecimals};
    Cell c = r.cell[i];
    int siDecimals = r.siDecimals;
    const UnitScale* base = &si;
    UnitScale fineSi;
    if (fine && (q == Quantity::kLength || q == Quantity::kTime)) {
        const auto& f = q == Quantity::kLength ? kFineLength : kFineTime;
        siDecimals = q == Quantity::kLength ? kFineLengthDecimals : kFineTimeDecimals;
        fineSi = {QString::fromUtf8(f[0].unit), f[0].siPerUnit, siDecimals};
        base = &fineSi;
        c = f[i];
    }
    UnitScale s{QString::fromUtf8(c.unit), c.siPerUnit, siDecimals};
    s.decimals = decimalsIn(*base, s, siDecimals);
    return s;
}

int decimalsIn(const UnitScale& from, const UnitScale& to, int decimals) {
    if (from.siPerUnit == to.siPerUnit) return decimals;
    // resolution 10^-d in `from` is 10^-d * from/to in `to`; the small epsilon keeps exact
    // powers of ten (MPa -> bar) from rounding up
    const double d = decimals + std::log10(to.siPerUnit / from.siPerUnit);
    return std::clamp(static_cast<int>(std::ceil(d - 1e-9)), 0, 8);
}

std::optional<MetricUnit> metricUnit(std::string_view metric) {
    const auto us = metric.rfind('_');
    if (us == std::string_view::npos) return std::nullopt;
    const std::string_view u = metric.substr(us + 1);
    if (u == "kN") return MetricUnit{Quantity::kForce, false, 1e3};
    if (u == "m") return MetricUnit{Quantity::kLength, false, 1};
    if (u == "mm") return MetricUnit{Quantity::kLength, true, 1e-3};
    return std::nullopt;
}

UnitSystem currentUnitSystem() { return gCurrent.load(std::memory_order_relaxed); }
void setCurrentUnitSystem(UnitSystem u) { gCurrent.store(u, std::memory_order_relaxed); }

UnitScale shownScale(Quantity q, bool fine) { return unitScale(currentUnitSystem(), q, fine); }

ShownMetric shownMetric(std::string_view metric, double value, int siDecimals) {
    const std::optional<MetricUnit> m = metricUnit(metric);
    if (!m) return {value, {}, siDecimals};
    const UnitScale si = unitScale(UnitSystem::kSi, m->quantity, m->fine);
    const UnitScale s = shownScale(m->quantity, m->fine);
    // shown in the metric's own unit: the value as the CLI prints it, untouched
    if (s.siPerUnit == m->siPerMetricUnit) return {value, s.unit, siDecimals};
    return {s.toShown(value * m->siPerMetricUnit), s.unit, decimalsIn(si, s, siDecimals)};
}

}  // namespace heavelab::ui
