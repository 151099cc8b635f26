#include "ui/views/report/report_charts.h"

#include <algorithm>
#include <array>

#include "ui/session/run_store.h"
#include "ui/views/decimator.h"
#include "ui/views/trace_catalog.h"

namespace heavelab::ui {

TimeChartSpec timeChartOfStores(const std::vector<const RunStore*>& lanes, const std::vector<Sig>& sigs,
                                double t0, double t1, const ReportChartOptions& options) {
    static constexpr std::array<Qt::PenStyle, 3> kLaneStyle{Qt::SolidLine, Qt::DashLine, Qt::DotLine};
    TimeChartSpec spec;
    spec.t0 = t0;
    spec.t1 = t1 > t0 ? t1 : t0 + 1.0;
    std::vector<Quantity> axes;  // quantity of axis 0, 1
    std::vector<std::pair<Sig, int>> shown;
    for (Sig s : sigs) {
        const Quantity q = traceInfo(s).quantity;
        auto it = std::find(axes.begin(), axes.end(), q);
        if (it == axes.end()) {
            if (axes.size() == 2) continue;
            axes.push_back(q);
            it = axes.end() - 1;
        }
        shown.emplace_back(s, static_cast<int>(it - axes.begin()));
    }
    for (std::size_t a = 0; a < axes.size(); ++a) {
        const DisplayScale ds = displayScale(axes[a], options.aboutStatic);
        spec.yTitle[a] = QStringLiteral("%1 [%2]").arg(quantityName(axes[a]), ds.unit);
    }
    const double width = (spec.t1 - spec.t0) / std::max(1, options.columns);
    const bool many = lanes.size() > 1;
    for (std::size_t l = 0; l < lanes.size(); ++l) {
        const RunStore& store = *lanes[l];
        std::vector<DecimationField> fields;
        for (const auto& [s, axis] : shown) {
            const DisplayScale ds = displayScale(traceInfo(s).quantity, options.aboutStatic);
            const double offset = options.aboutStatic ? store.staticRow()[static_cast<std::size_t>(s)] : 0.0;
            fields.push_back({s, ds.factor, offset});
        }
        std::vector<QList<QPointF>> out;
        std::vector<FieldRange> ranges;
        if (!store.empty()) {
            const long k0 = store.lowerBound(spec.t0);
            const long k1 = std::min(store.rows(), store.lowerBound(spec.t1) + 1);
            decimateMinMax(store, k0, k1, width, spec.t0, spec.t1, fields, out, ranges);
        }
        out.resize(fields.size());
        for (std::size_t i = 0; i < shown.size(); ++i) {
            const TraceInfo& t = traceInfo(shown[i].first);
            const QString name =
                many ? QStringLiteral("%1 \u00b7 %2").arg(t.label, QChar(u'A' + static_cast<int>(l))) : t.label;
            spec.lines.push_back({name, t.color, shown[i].second, kLaneStyle[std::min<std::size_t>(l, 2)]});
            spec.points.push_back(std::move(out[i]));
        }
    }
    if (options.markEdits && !lanes.empty())
        for (const Marker& m : lanes.front()->markers())
            if (m.kind == MarkerKind::kEdit && m.t >= spec.t0 && m.t <= spec.t1) spec.events.emplace_back(m.t, m.label);
    fitTimeChartAxes(spec, axes.empty() ? 0.0 : layoutToShown(axes.front(), options.aboutStatic, options.minSpan));
    return spec;
}

}  // namespace heavelab::ui
