// Display units of the parameter controls. The model is SI throughout; the controls show the
// engineering units of the rig (kN, kN/m, kN*s/m, ms for the delay, MPa for pressure).
// display value = SI value * factor. Thread: pure functions, any thread.
#pragma once

#include <QString>

#include "model/physics/params.h"
#include "ui/session/messages.h"

namespace heavelab::ui {

struct DisplayUnit {
    QString unit;       // "kN", "kN/m", "m", "" for dimensionless
    double factor = 1;  // display = SI * factor
};

DisplayUnit displayUnit(P id);
// The SI unit of the table, typeset for people ("m/s^2" -> "m/s²", "N*s/m" -> "N·s/m").
QString prettyUnit(std::string_view siUnit);

}  // namespace heavelab::ui
