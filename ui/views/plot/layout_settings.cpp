#include "ui/views/plot/layout_settings.h"

#include <QSettings>
#include <QStringList>

#include <algorithm>

namespace heavelab::ui {

void writeChartLayout(QSettings& s, const std::vector<ChartConfig>& charts) {
    s.beginWriteArray(QStringLiteral("charts"), static_cast<int>(charts.size()));
    for (std::size_t i = 0; i < charts.size(); ++i) {
        s.setArrayIndex(static_cast<int>(i));
        const ChartConfig& c = charts[i];
        QStringList keys;
        for (Sig sig : c.traces)
            keys << QString::fromUtf8(signalSpec(sig).key.data(), static_cast<qsizetype>(signalSpec(sig).key.size()));
        s.setValue(QStringLiteral("traces"), keys);
        s.setValue(QStringLiteral("yMode"), yModeName(c.mode));
        s.setValue(QStringLiteral("fixedLo"), c.fixedLo);
        s.setValue(QStringLiteral("fixedHi"), c.fixedHi);
    }
    s.endArray();
}

std::vector<ChartConfig> readChartLayout(QSettings& s, int maxCharts) {
    const int n = s.beginReadArray(QStringLiteral("charts"));
    const auto defaults = defaultCharts();
    std::vector<ChartConfig> out;
    for (int i = 0; i < std::min(n, maxCharts); ++i) {
        s.setArrayIndex(i);
        ChartConfig c = defaults[static_cast<std::size_t>(i)];
        if (s.contains(QStringLiteral("traces"))) {
            c.traces.clear();
            for (const QString& k : s.value(QStringLiteral("traces")).toStringList())
                if (const SignalSpec* spec = findSignal(k.toStdString())) c.traces.push_back(spec->id);
        }
        const QString mode = s.value(QStringLiteral("yMode")).toString();
        for (YMode m : {YMode::kAuto, YMode::kFixed, YMode::kAboutStatic})
            if (mode == yModeName(m)) c.mode = m;
        c.fixedLo = s.value(QStringLiteral("fixedLo"), c.fixedLo).toDouble();
        c.fixedHi = s.value(QStringLiteral("fixedHi"), c.fixedHi).toDouble();
        if (!(c.fixedHi > c.fixedLo)) c.mode = c.mode == YMode::kFixed ? YMode::kAuto : c.mode;
        out.push_back(c);
    }
    s.endArray();
    return out;
}

}  // namespace heavelab::ui
