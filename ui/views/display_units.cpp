#include "ui/views/display_units.h"

namespace heavelab::ui {

QString prettyUnit(std::string_view siUnit) {
    if (siUnit == "-") return {};
    QString u = qstr(siUnit);
    u.replace(QStringLiteral("^2"), QStringLiteral("\u00b2"));
    u.replace(QStringLiteral("^3"), QStringLiteral("\u00b3"));
    u.replace(QLatin1Char('*'), QStringLiteral("\u00b7"));
    return u;
}

DisplayUnit displayUnit(P id) {
    const std::string_view si = paramSpec(id).unit;
    if (id == P::tau_d) return {QStringLiteral("ms"), 1e3};
    if (si == "N") return {QStringLiteral("kN"), 1e-3};
    if (si == "N/m") return {QStringLiteral("kN/m"), 1e-3};
    if (si == "N*s/m") return {QStringLiteral("kN\u00b7s/m"), 1e-3};
    if (si == "Pa") return {QStringLiteral("MPa"), 1e-6};
    return {prettyUnit(si), 1.0};
}

}  // namespace heavelab::ui
