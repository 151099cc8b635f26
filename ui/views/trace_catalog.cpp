#include "ui/views/trace_catalog.h"

namespace heavelab::ui {

const std::vector<TraceInfo>& traceCatalog() {
    // Okabe-Ito and Tableau colours: distinguishable with the common colour-vision deficiencies
    static const std::vector<TraceInfo> cat = [] {
        std::vector<TraceInfo> v{
            {Sig::heave, QStringLiteral("vessel heave x1"), QStringLiteral("x1"), Quantity::kLength, QColor(0, 114, 178), 1},
            {Sig::act_ext, QStringLiteral("actuator extension x5"), QStringLiteral("x5"), Quantity::kLength, QColor(204, 121, 167), -1},
            {Sig::comp, QStringLiteral("compensator x7"), QStringLiteral("x7"), Quantity::kLength, QColor(230, 159, 0), 0},
            {Sig::block, QStringLiteral("travelling block x9"), QStringLiteral("x9"), Quantity::kLength, QColor(0, 158, 115), 0},
            {Sig::upper, QStringLiteral("upper string x11"), QStringLiteral("x11"), Quantity::kLength, QColor(86, 180, 233), -1},
            {Sig::lower, QStringLiteral("lower string x13"), QStringLiteral("x13"), Quantity::kLength, QColor(120, 94, 240), -1},
            {Sig::bit_pos, QStringLiteral("bit x_b"), QStringLiteral("x_b"), Quantity::kLength, QColor(213, 94, 0), 0},
            {Sig::bit_vel, QStringLiteral("bit velocity v_b"), QStringLiteral("v_b"), Quantity::kVelocity, QColor(140, 86, 75), -1},
            {Sig::stroke, QStringLiteral("stroke x7 \u2212 x1"), QStringLiteral("stroke"), Quantity::kLength, QColor(230, 159, 0), 1},
            {Sig::bit_load, QStringLiteral("bit load F_c (weight on bit)"), QStringLiteral("F_c"), Quantity::kForce, QColor(192, 57, 43), 2},
            {Sig::rope_load, QStringLiteral("wire-rope load T2"), QStringLiteral("T2"), Quantity::kForce, QColor(44, 62, 80), 3},
            {Sig::act_force, QStringLiteral("actuator force F_act"), QStringLiteral("F_act"), Quantity::kForce, QColor(148, 103, 189), 1},
            {Sig::hook_load, QStringLiteral("hook load T3"), QStringLiteral("T3"), Quantity::kForce, QColor(0, 114, 178), -1},
            {Sig::lower_tension, QStringLiteral("lower-string tension T4"), QStringLiteral("T4"), Quantity::kForce, QColor(0, 158, 115), -1},
            {Sig::sub_z, QStringLiteral("sub closure x15 \u2212 x13"), QStringLiteral("z_sub"), Quantity::kLength, QColor(127, 127, 127), -1},
            {Sig::sub_force, QStringLiteral("sub force F_sub"), QStringLiteral("F_sub"), Quantity::kForce, QColor(230, 159, 0), -1},
            {Sig::air_force, QStringLiteral("air-spring force F_air"), QStringLiteral("F_air"), Quantity::kForce, QColor(86, 180, 233), -1},
            {Sig::air_pressure, QStringLiteral("air pressure p"), QStringLiteral("p"), Quantity::kPressure, QColor(204, 121, 167), -1},
        };
        for (std::size_t i = 0; i < v.size(); ++i)
            if (static_cast<std::size_t>(v[i].sig) != i) qFatal("traceCatalog: not in Sig order");
        if (v.size() != kSignalCount) qFatal("traceCatalog: one row per signal");
        return v;
    }();
    return cat;
}

const TraceInfo& traceInfo(Sig s) { return traceCatalog()[static_cast<std::size_t>(s)]; }

DisplayScale displayScale(Quantity q, bool aboutStatic) {
    const UnitScale s = shownScale(q, aboutStatic);
    return {s.unit, 1.0 / s.siPerUnit, s.decimals};
}

double layoutToShown(Quantity q, bool aboutStatic, double layoutValue) {
    return shownScale(q, aboutStatic).toShown(unitScale(UnitSystem::kSi, q, aboutStatic).toSi(layoutValue));
}

double shownToLayout(Quantity q, bool aboutStatic, double shown) {
    return unitScale(UnitSystem::kSi, q, aboutStatic).toShown(shownScale(q, aboutStatic).toSi(shown));
}

QString yModeName(YMode m) {
    switch (m) {
        case YMode::kAuto: return QStringLiteral("auto");
        case YMode::kFixed: return QStringLiteral("fixed");
        case YMode::kAboutStatic: return QStringLiteral("about static");
    }
    return {};
}

std::vector<ChartConfig> defaultCharts() {
    std::vector<ChartConfig> charts{
        // millimetre motion must be visible: offsets of 0, -0.42 and -1.09 m removed
        {QStringLiteral("Motion about the static position"), {}, YMode::kAboutStatic, 0, 1, 2.0},
        {QStringLiteral("Heave, stroke and actuator force"), {}, YMode::kAuto, 0, 1, 0.004},
        // a 10 kN minimum span: 0.24 kN p-p (sub on) looks flat, 4.3 kN (sub off) does not
        {QStringLiteral("Bit load"), {}, YMode::kAuto, 0, 1, 10.0},
        {QStringLiteral("Wire-rope load"), {}, YMode::kAuto, 0, 1, 5.0},
    };
    for (const TraceInfo& t : traceCatalog())
        if (t.defaultChart >= 0) charts[static_cast<std::size_t>(t.defaultChart)].traces.push_back(t.sig);
    return charts;
}

}  // namespace heavelab::ui
