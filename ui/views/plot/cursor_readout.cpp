#include "ui/views/plot/cursor_readout.h"

#include <QFont>
#include <QLabel>
#include <QObject>
#include <QStringList>

#include "ui/session/run_store.h"
#include "ui/session/session_types.h"

namespace heavelab::ui {

QLabel* makeReadoutLabel(QWidget* parent) {
    auto* readout = new QLabel(parent);
    readout->setObjectName(QStringLiteral("cursorReadout"));
    readout->setTextFormat(Qt::PlainText);
    readout->setTextInteractionFlags(Qt::TextSelectableByMouse);
    readout->setWordWrap(true);  // at 1024 px the values flow onto a second line, never cut
    QFont mono(QStringLiteral("Monospace"));
    mono.setStyleHint(QFont::TypeWriter);
    mono.setPointSizeF(8);
    readout->setFont(mono);
    readout->setContentsMargins(8, 2, 8, 2);
    readout->setMinimumWidth(100);
    return readout;
}

QString readoutHint() {
    return QObject::tr("Hover a chart to read the values \u00b7 wheel: zoom time \u00b7 drag: pan "
                       "through the run \u00b7 double-click: follow live \u00b7 Traces: choose signals "
                       "and y axis");
}

std::optional<QString> readoutText(const std::vector<PlotChart>& charts, const std::vector<const RunStore*>& stores, double t) {
    const RunStore& laneA = *stores.front();
    const long k = laneA.nearest(t);
    if (laneA.row(k) == nullptr) return std::nullopt;
    QStringList groups;
    groups << QObject::tr("t = %1 s").arg(laneA.time(k), 0, 'f', 3);
    const bool lanes = stores.size() > 1;
    for (const PlotChart& c : charts) {
        QStringList parts;
        for (std::size_t i = 0; i < c.shown.size(); ++i) {
            const auto s = static_cast<std::size_t>(c.shown[i]);
            const DisplayScale ds = c.scaleOf(c.axisOf[i]);
            QStringList values;
            for (std::size_t l = 0; l < stores.size(); ++l) {
                const float* row = stores[l]->row(k);
                if (row == nullptr) continue;
                const double off = c.aboutStatic() ? stores[l]->staticRow()[s] : 0.0;
                const double v = (static_cast<double>(row[s]) - off) * ds.factor;
                values << (lanes ? laneName(static_cast<int>(l)) + QLatin1Char(' ') : QString()) +
                              QString::number(v, 'f', ds.decimals);
            }
            parts << QStringLiteral("%1 %2 %3").arg(traceInfo(c.shown[i]).shortName, values.join(QLatin1Char(' ')), ds.unit);
        }
        if (!parts.isEmpty()) groups << parts.join(QStringLiteral("  "));
    }
    return groups.join(QStringLiteral(" | "));
}

}  // namespace heavelab::ui
