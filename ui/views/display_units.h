// Display units of the parameter controls in the current unit system (unit_system.h). The model
// is SI throughout; the controls show the rig's units: kN, kN/m, kN*s/m, MPa in SI, t, t/m, bar
// in metric drilling, klbf, klbf/ft, psi, ft in oilfield; the delay tau_d in ms in all three.
// Thread: pure functions, any thread.
#pragma once

#include <QString>

#include "model/physics/params.h"
#include "ui/session/messages.h"
#include "ui/views/unit_system.h"

namespace heavelab::ui {

// The parameter's unit in system u. decimals: ParamSpec::displayDecimals (given for the SI
// system) carried over to u at the same resolution, or -1 for automatic.
UnitScale displayUnit(P id, UnitSystem u);
inline UnitScale displayUnit(P id) { return displayUnit(id, currentUnitSystem()); }
// The SI unit of the table, typeset for people ("m/s^2" -> "m/s²", "N*s/m" -> "N·s/m").
QString prettyUnit(std::string_view siUnit);

}  // namespace heavelab::ui
