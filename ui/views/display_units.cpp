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

UnitScale displayUnit(P id, UnitSystem u) {
    const ParamSpec& spec = paramSpec(id);
    const std::optional<Quantity> q = quantityOfSiUnit(spec.unit);
    // every unit of the parameter table has a quantity (a UI test checks it)
    if (!q) return {prettyUnit(spec.unit), 1.0, spec.displayDecimals};
    const bool fine = id == P::tau_d;  // a transport delay of tens of milliseconds
    UnitScale s = unitScale(u, *q, fine);
    s.decimals = spec.displayDecimals < 0
                     ? -1
                     : decimalsIn(unitScale(UnitSystem::kSi, *q, fine), s, spec.displayDecimals);
    return s;
}

}  // namespace heavelab::ui
