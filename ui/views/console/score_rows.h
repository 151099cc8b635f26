// The score breakdown as text, one row per rule in the scorer's order (its rules, then its
// expected reactions): the rule's name, what was measured with its unit ("–" while the rule has
// no data) and the points earned of the rule's weight ("28.4 / 40"). The one table the live
// score panel, the replay's score panel and the debrief all print, so a session reads the same
// wherever it is shown. Thread: any (Qt Core only).
#pragma once

#include <QString>
#include <QStringList>

#include <vector>

#include "ui/session/console_types.h"

namespace heavelab::ui {

struct ScoreRowText {
    QString rule;
    QString measured;
    QString points;
    bool operator==(const ScoreRowText&) const = default;
};

// The column titles: "Rule", "Measured", "Points".
QStringList scoreRowHeader();
std::vector<ScoreRowText> scoreRowTexts(const ScoreSnapshot& score);

}  // namespace heavelab::ui
