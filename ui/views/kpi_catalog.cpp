#include "ui/views/kpi_catalog.h"

#include "ui/views/unit_system.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace heavelab::ui {
namespace {

constexpr std::size_t kDockRows = 10;

constexpr std::array<KpiDef, 20> kKpis{{
    {"bit_mean_kN", "Bit load mean", "kN", 1, 3, "Arithmetic mean of the bit load F_c."},
    {"bit_pp_kN", "Bit load peak-to-peak", "kN", 1, 3, "max(F_c) - min(F_c)."},
    {"bit_std_kN", "Bit load \u03c3", "kN", 1, 3, "Population standard deviation of F_c."},
    {"liftoffs", "Bit lift-offs", "", 1, 0, "Sample pairs with F_c > 0 followed by F_c <= 0."},
    {"off_bottom_frac", "Time off bottom", "%", 100, 2, "Share of samples with F_c <= 0."},
    {"rope_pp_kN", "Rope load peak-to-peak", "kN", 1, 3, "max - min of the wire-rope load T2."},
    {"rope_hf_rms_kN", "Rope load HF RMS", "kN", 1, 3,
     "RMS of the part of T2 at or above f_hf (1 Hz): the spikes and ringing at stroke reversals."},
    {"bit_hf_rms_kN", "Bit load HF RMS", "kN", 1, 3, "RMS of the part of F_c at or above f_hf."},
    {"stroke_pp_m", "Stroke peak-to-peak", "m", 1, 4, "max - min of the stroke x7 - x1."},
    {"act_force_pp_kN", "Actuator force peak-to-peak", "kN", 1, 2, "max - min of F_act."},
    // the rest: the report and the study views
    {"bit_min_kN", "Bit load minimum", "kN", 1, 3, "Smallest bit load F_c."},
    {"bit_max_kN", "Bit load maximum", "kN", 1, 3, "Largest bit load F_c."},
    {"rope_mean_kN", "Rope load mean", "kN", 1, 3, "Arithmetic mean of the wire-rope load T2."},
    {"rope_std_kN", "Rope load \u03c3", "kN", 1, 3, "Population standard deviation of T2."},
    {"act_force_mean_kN", "Actuator force mean", "kN", 1, 2, "Arithmetic mean of F_act."},
    {"bit_disp_pp_mm", "Bit displacement peak-to-peak", "mm", 1, 1, "max - min of the bit position."},
    {"comp_disp_pp_mm", "Compensator displacement peak-to-peak", "mm", 1, 1,
     "max - min of the compensator position."},
    {"block_disp_pp_mm", "Travelling block displacement peak-to-peak", "mm", 1, 1,
     "max - min of the travelling block position."},
    {"sub_z_mean_m", "Impedance sub compression mean", "m", 1, 4, "Mean compression of the impedance sub."},
    {"sub_z_pp_mm", "Impedance sub compression peak-to-peak", "mm", 1, 2,
     "max - min of the impedance sub compression."},
}};
static_assert(kDockRows <= kKpis.size());

}  // namespace

std::span<const KpiDef> kpiTable() { return kKpis; }
std::span<const KpiDef> dockKpis() { return std::span<const KpiDef>(kKpis).first(kDockRows); }

const KpiDef* findKpi(std::string_view metric) {
    const auto it = std::find_if(kKpis.begin(), kKpis.end(), [&](const KpiDef& d) { return metric == d.metric; });
    return it == kKpis.end() ? nullptr : &*it;
}

QString kpiUnit(std::string_view metric) {
    const KpiDef* d = findKpi(metric);
    if (d == nullptr) return {};
    const ShownMetric m = shownMetric(metric, 1.0, d->decimals);
    return m.unit.isEmpty() ? QString::fromUtf8(d->unit) : m.unit;
}

QString kpiTitle(std::string_view metric) {
    const KpiDef* d = findKpi(metric);
    if (d == nullptr) return QString::fromUtf8(metric.data(), static_cast<qsizetype>(metric.size()));
    const QString label = QString::fromUtf8(d->label);
    const QString unit = kpiUnit(metric);
    return unit.isEmpty() ? label : QStringLiteral("%1 [%2]").arg(label, unit);
}

double kpiShown(std::string_view metric, double value) {
    const KpiDef* d = findKpi(metric);
    if (d == nullptr) return value;
    const ShownMetric m = shownMetric(metric, value * d->factor, d->decimals);
    return m.unit.isEmpty() ? value * d->factor : m.value;
}

QString significantText(double v, int digits) {
    if (std::isnan(v)) return QStringLiteral("\u2013");
    if (std::isinf(v)) return v > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
    if (v == 0.0) return QStringLiteral("0");
    digits = std::clamp(digits, 1, 6);
    char buf[64];
    // the exponent after rounding to `digits` (9.9996 -> 10.00, not 9.9996)
    std::snprintf(buf, sizeof buf, "%.*e", digits - 1, v);
    const int exponent = std::atoi(std::strchr(buf, 'e') + 1);
    const int decimals = digits - 1 - exponent;
    if (decimals > 6 || exponent >= 6) return QString::fromLatin1(buf);
    // whole numbers of more digits than asked: rounded at the last significant one (123456 -> 123500)
    const double unit = decimals < 0 ? std::pow(10.0, -decimals) : 1.0;
    std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals), decimals < 0 ? std::round(v / unit) * unit : v);
    return QString::fromLatin1(buf);
}

}  // namespace heavelab::ui
