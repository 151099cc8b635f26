#include "ui/views/plot/plot_markers.h"

#include <algorithm>
#include <utility>

#include "ui/session/run_store.h"
#include "ui/views/charts/chart_widget.h"

namespace heavelab::ui {
namespace {

using TimedLabels = std::vector<std::pair<double, QString>>;

// Scatter `scatter` of chart c (-1: the chart has none) at the points of trace sig.
void placeScatter(PlotChart& c, int scatter, const QList<QPointF>& pts, Sig sig, const SignalRow& staticRow) {
    if (scatter < 0) return;
    const auto i = std::find(c.shown.begin(), c.shown.end(), sig) - c.shown.begin();
    const DisplayScale ds = c.scaleOf(c.axisOf[static_cast<std::size_t>(i)]);
    const double off = c.aboutStatic() ? staticRow[static_cast<std::size_t>(sig)] : 0.0;
    QList<QPointF> out;
    out.reserve(pts.size());
    for (const QPointF& p : pts) out.append(QPointF(p.x(), (p.y() - off) * ds.factor));
    c.w->setScatterPoints(scatter, out);
}

}  // namespace

void placeMarkers(std::vector<PlotChart>& charts, const std::vector<const RunStore*>& stores, TimeRange view) {
    TimedLabels events, exercise;
    for (PlotChart& c : charts) {
        for (std::size_t l = 0; l < stores.size(); ++l) {
            const auto& ms = stores[l]->markers();
            auto it = std::lower_bound(ms.begin(), ms.end(), view.start,
                                       [](const Marker& m, double t) { return m.t < t; });
            QList<QPointF> rev, lift;
            for (; it != ms.end() && it->t <= view.end; ++it) {
                if (it->kind == MarkerKind::kStrokeReversal) rev.append(QPointF(it->t, it->value));
                else if (it->kind == MarkerKind::kLiftOff) lift.append(QPointF(it->t, it->value));
                else if (&c != &charts.front()) continue;  // the lines are collected once
                else if (it->kind == MarkerKind::kEvent) {
                    // the same event in every lane: one line
                    if (exercise.empty() || exercise.back().first != it->t || exercise.back().second != it->label)
                        exercise.emplace_back(it->t, it->label);
                } else {
                    events.emplace_back(it->t, it->label);
                }
            }
            placeScatter(c, c.reversals[l], rev, Sig::stroke, stores[l]->staticRow());
            placeScatter(c, c.liftOffs[l], lift, Sig::bit_load, stores[l]->staticRow());
        }
    }
    std::sort(events.begin(), events.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::sort(exercise.begin(), exercise.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    exercise.erase(std::unique(exercise.begin(), exercise.end()), exercise.end());
    for (PlotChart& c : charts) {
        c.w->setEventLines(events);
        c.w->setExerciseLines(exercise);
    }
}

}  // namespace heavelab::ui
