// Min/max decimation for the live charts: one pass over the visible samples, one bucket per
// pixel column, keeping each bucket's minimum and maximum (in time order) per field. Buckets
// are aligned to absolute time (floor(t / width)), so a scrolling window does not shimmer.
// A bucket with one or two samples keeps them as they are, so zoomed-in views show raw data.
// Thread: pure functions, used on the UI thread.
#pragma once

#include <QList>
#include <QPointF>

#include <cstddef>
#include <span>
#include <vector>

#include "ui/history_buffer.h"

namespace heavelab::ui {

struct DecimationField {
    double PlotSample::*field = &PlotSample::t;
    double scale = 1.0;  // display factor (e.g. 1e-3 for N -> kN)
};

struct FieldRange {
    double min = 0, max = 0;
    bool valid = false;
};

// Decimates samples [i0, i1) of h into out[f] (cleared first) for every field f, with buckets
// of bucketWidth seconds. ranges[f] receives the min/max of the samples in [t0, t1].
void decimateMinMax(const HistoryBuffer& h, std::size_t i0, std::size_t i1, double bucketWidth,
                    double t0, double t1, std::span<const DecimationField> fields,
                    std::vector<QList<QPointF>>& out, std::vector<FieldRange>& ranges);

// Douglas-Peucker simplification in pixel space, in place: drops every point that lies within
// tolPx of the line through its kept neighbours, with (x, y) scaled by (sx, sy) px per unit.
// Smooth traces (heave, stroke) shrink to a few dozen points; spiky ones keep their extremes.
// The result deviates from the input polyline by at most tolPx pixels.
void simplifyPolyline(QList<QPointF>& points, double sx, double sy, double tolPx);

}  // namespace heavelab::ui
