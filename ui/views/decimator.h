// Min/max decimation for the charts: one pass over the visible rows of the run store, one
// bucket per pixel column, keeping each bucket's minimum and maximum (in time order) per field.
// Buckets are aligned to absolute time (floor(t / width)), so a scrolling window does not
// shimmer. A bucket with one or two samples keeps them as they are, so zoomed-in views show
// raw data. Thread: pure functions, used on the UI thread.
#pragma once

#include <QList>
#include <QPointF>

#include <cstddef>
#include <span>
#include <vector>

#include "ui/session/run_store.h"

namespace heavelab::ui {

struct DecimationField {
    Sig sig = Sig::heave;
    double scale = 1.0;   // SI -> display
    double offset = 0.0;  // SI value subtracted first (the static value in "about static")
};

struct FieldRange {
    double min = 0, max = 0;
    bool valid = false;
};

// Decimates rows [k0, k1) of the store into out[f] (cleared first) for every field f, with
// buckets of bucketWidth seconds. ranges[f] receives the min/max of the rows in [t0, t1].
void decimateMinMax(const RunStore& store, long k0, long k1, double bucketWidth, double t0,
                    double t1, std::span<const DecimationField> fields,
                    std::vector<QList<QPointF>>& out, std::vector<FieldRange>& ranges);

// Douglas-Peucker simplification in pixel space, in place: drops every point that lies within
// tolPx of the line through its kept neighbours, with (x, y) scaled by (sx, sy) px per unit.
// The result deviates from the input polyline by at most tolPx pixels.
void simplifyPolyline(QList<QPointF>& points, double sx, double sy, double tolPx);

}  // namespace heavelab::ui
