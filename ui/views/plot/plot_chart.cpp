#include "ui/views/plot/plot_chart.h"

#include <QObject>

#include <algorithm>

#include "ui/session/session_types.h"
#include "ui/views/charts/chart_widget.h"
#include "ui/views/plot/y_axes.h"

namespace heavelab::ui {

DisplayScale PlotChart::scaleOf(int axis) const {
    return displayScale(axes[static_cast<std::size_t>(axis)].quantity, aboutStatic());
}

QString PlotChart::axisTitle(int axis) const {
    return (aboutStatic() ? QStringLiteral("\u0394 ") : QString()) +
           quantityName(axes[static_cast<std::size_t>(axis)].quantity) +
           QStringLiteral(" [%1]").arg(scaleOf(axis).unit);
}

void buildPlotChart(PlotChart& c, int index, int lanes) {
    planAxes(c);
    const int nl = std::max(1, lanes);
    static const Qt::PenStyle kLaneStyle[] = {Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    std::vector<ChartWidget::Line> lines;
    for (std::size_t i = 0; i < c.shown.size(); ++i) {
        const TraceInfo& t = traceInfo(c.shown[i]);
        for (int l = 0; l < nl; ++l)
            // with lanes the legend uses the short names, or it would not fit one row
            lines.push_back({nl > 1 ? QStringLiteral("%1 \u00b7 %2").arg(t.shortName, laneName(l)) : t.label, t.color,
                             c.axisOf[i], kLaneStyle[l % 3]});
    }
    // markers: the kind by shape (reversal circle, lift-off triangle), the lane by colour
    static const QColor kReversal[] = {QColor(20, 20, 20), QColor(0, 114, 178), QColor(204, 121, 167)};
    static const QColor kLiftOff[] = {QColor(255, 140, 0), QColor(0, 114, 178), QColor(204, 121, 167)};
    std::vector<ChartWidget::ScatterStyle> scatters;
    c.reversals.assign(static_cast<std::size_t>(nl), -1);
    c.liftOffs.assign(static_cast<std::size_t>(nl), -1);
    for (std::size_t i = 0; i < c.shown.size(); ++i) {
        for (int l = 0; l < nl; ++l) {
            const QString suffix = nl > 1 ? QStringLiteral(" \u00b7 %1").arg(laneName(l)) : QString();
            if (c.shown[i] == Sig::stroke) {
                c.reversals[static_cast<std::size_t>(l)] = static_cast<int>(scatters.size());
                scatters.push_back({(nl > 1 ? QObject::tr("reversal") : QObject::tr("stroke reversal")) + suffix,
                                    kReversal[l % 3], ChartWidget::Shape::kCircle, l == 0 ? 6.0 : 5.0, c.axisOf[i]});
            }
            if (c.shown[i] == Sig::bit_load) {
                c.liftOffs[static_cast<std::size_t>(l)] = static_cast<int>(scatters.size());
                scatters.push_back({(nl > 1 ? QObject::tr("lift-off") : QObject::tr("bit lift-off")) + suffix,
                                    kLiftOff[l % 3], ChartWidget::Shape::kTriangle, 9, c.axisOf[i]});
            }
        }
    }
    c.w->setSeries(lines, scatters);
    resetAxes(c, index);
    c.fields.assign(c.shown.size(), {});
}

}  // namespace heavelab::ui
