#include "ui/views/console/score_rows.h"

#include <QCoreApplication>

#include <cmath>

namespace heavelab::ui {

QStringList scoreRowHeader() {
    return {QCoreApplication::translate("heavelab::ui::ScorePanel", "Rule"), QCoreApplication::translate("heavelab::ui::ScorePanel", "Measured"),
            QCoreApplication::translate("heavelab::ui::ScorePanel", "Points")};
}

std::vector<ScoreRowText> scoreRowTexts(const ScoreSnapshot& s) {
    std::vector<ScoreRowText> rows;
    rows.reserve(s.rules.size());
    for (const ScoreLine& l : s.rules) {
        // a rule without data yet (nothing scored so far, a fault not reached) has no value
        const QString measured = std::isfinite(l.value) ? QStringLiteral("%1 %2").arg(l.value, 0, 'g', 4).arg(l.unit).trimmed()
                                                        : QStringLiteral("\u2013");
        rows.push_back({l.name, measured, QStringLiteral("%1 / %2").arg(l.points, 0, 'f', 1).arg(l.maxPoints, 0, 'f', 0)});
    }
    return rows;
}

}  // namespace heavelab::ui
