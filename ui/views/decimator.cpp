#include "ui/views/decimator.h"

#include <algorithm>
#include <cmath>

namespace heavelab::ui {
namespace {

struct Bucket {
    double minV = 0, maxV = 0, minT = 0, maxT = 0;
};

}  // namespace

void decimateMinMax(const RunStore& store, long k0, long k1, double bucketWidth, double t0,
                    double t1, std::span<const DecimationField> fields,
                    std::vector<QList<QPointF>>& out, std::vector<FieldRange>& ranges) {
    const std::size_t nf = fields.size();
    out.resize(nf);
    ranges.assign(nf, FieldRange{});
    for (auto& o : out) o.clear();
    k0 = std::max(k0, store.firstRow());
    k1 = std::min(k1, store.rows());
    if (k1 <= k0 || nf == 0) return;

    const double dt = store.dt();
    const std::size_t expected = std::min<std::size_t>(
        static_cast<std::size_t>(k1 - k0),
        2 * static_cast<std::size_t>(static_cast<double>(k1 - k0) * dt / bucketWidth + 2));
    for (auto& o : out) o.reserve(static_cast<qsizetype>(expected));

    std::vector<Bucket> b(nf);
    long long col = 0;
    std::size_t count = 0;
    auto flush = [&] {
        for (std::size_t f = 0; f < nf; ++f) {
            const Bucket& k = b[f];
            if (count == 1 || k.minT == k.maxT) {
                out[f].append(QPointF(k.minT, k.minV));
                if (k.maxV != k.minV) out[f].append(QPointF(k.maxT, k.maxV));
            } else if (k.minT < k.maxT) {
                out[f].append(QPointF(k.minT, k.minV));
                out[f].append(QPointF(k.maxT, k.maxV));
            } else {
                out[f].append(QPointF(k.maxT, k.maxV));
                out[f].append(QPointF(k.minT, k.minV));
            }
        }
    };
    for (long i = k0; i < k1; ++i) {
        const float* row = store.row(i);
        if (row == nullptr) continue;
        const double t = static_cast<double>(i) * dt;
        const auto c = static_cast<long long>(std::floor(t / bucketWidth));
        if (count > 0 && c != col) {
            flush();
            count = 0;
        }
        col = c;
        const bool inView = t >= t0 && t <= t1;
        for (std::size_t f = 0; f < nf; ++f) {
            const DecimationField& fd = fields[f];
            const double v = (static_cast<double>(row[static_cast<std::size_t>(fd.sig)]) - fd.offset) * fd.scale;
            Bucket& k = b[f];
            if (count == 0) {
                k = {v, v, t, t};
            } else {
                if (v < k.minV) { k.minV = v; k.minT = t; }
                if (v > k.maxV) { k.maxV = v; k.maxT = t; }
            }
            if (inView) {
                FieldRange& r = ranges[f];
                if (!r.valid) r = {v, v, true};
                else { r.min = std::min(r.min, v); r.max = std::max(r.max, v); }
            }
        }
        ++count;
    }
    if (count > 0) flush();
}

void simplifyPolyline(QList<QPointF>& points, double sx, double sy, double tolPx) {
    const qsizetype n = points.size();
    if (n < 3 || !(sx > 0) || !(sy > 0)) return;
    std::vector<char> keep(static_cast<std::size_t>(n), 0);
    keep.front() = keep.back() = 1;
    std::vector<std::pair<qsizetype, qsizetype>> stack{{0, n - 1}};
    const double tol2 = tolPx * tolPx;
    while (!stack.empty()) {
        const auto [i0, i1] = stack.back();
        stack.pop_back();
        const double ax = points[i0].x() * sx, ay = points[i0].y() * sy;
        const double dx = points[i1].x() * sx - ax, dy = points[i1].y() * sy - ay;
        const double len2 = dx * dx + dy * dy;
        double worst = -1;
        qsizetype at = -1;
        for (qsizetype i = i0 + 1; i < i1; ++i) {
            const double px = points[i].x() * sx - ax, py = points[i].y() * sy - ay;
            // squared perpendicular distance to the chord (distance to i0 if degenerate)
            const double cross = px * dy - py * dx;
            const double d2 = len2 > 0 ? cross * cross / len2 : px * px + py * py;
            if (d2 > worst) {
                worst = d2;
                at = i;
            }
        }
        if (at >= 0 && worst > tol2) {
            keep[static_cast<std::size_t>(at)] = 1;
            stack.emplace_back(i0, at);
            stack.emplace_back(at, i1);
        }
    }
    qsizetype w = 0;
    for (qsizetype i = 0; i < n; ++i)
        if (keep[static_cast<std::size_t>(i)]) points[w++] = points[i];
    points.resize(w);
}

}  // namespace heavelab::ui
