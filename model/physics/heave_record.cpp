// Measured heave (heave_record.h): reading, the not-a-knot cubic spline for missing rates, and
// the quintic Hermite interpolant.
#include "model/physics/heave_record.h"

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <stdexcept>

#include "model/physics/numeric_csv.h"
#include "model/physics/params.h"
#include "model/util/text_limits.h"

namespace heavelab {
namespace {

[[noreturn]] void failAt(const std::string& source, int line, const std::string& what) {
    throw std::invalid_argument(shortenForMessage(source) + ": line " + std::to_string(line) +
                                ": " + what);
}

// Not-a-knot cubic spline through (t_i, z_i), n >= 4: its second derivatives M_i solve
//   h_i-1 M_i-1 + 2 (h_i-1 + h_i) M_i + h_i M_i+1 = 6 (d_i - d_i-1),  d_i = (z_i+1 - z_i)/h_i,
// with the third derivative continuous at t_1 and t_n-2; then
//   v_i = d_i - h_i (2 M_i + M_i+1)/6,  v_n-1 = d_n-2 + h_n-2 (M_n-2 + 2 M_n-1)/6.
void splineRates(HeaveRecord& r) {
    const auto n = static_cast<Eigen::Index>(r.t.size());
    std::vector<double> h(static_cast<std::size_t>(n - 1)), d(h.size());
    for (std::size_t i = 0; i + 1 < r.t.size(); ++i) {
        h[i] = r.t[i + 1] - r.t[i];
        d[i] = (r.z[i + 1] - r.z[i]) / h[i];
    }
    std::vector<Eigen::Triplet<double>> tr;
    Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
    tr.emplace_back(0, 0, h[1]);
    tr.emplace_back(0, 1, -(h[0] + h[1]));
    tr.emplace_back(0, 2, h[0]);
    for (Eigen::Index i = 1; i + 1 < n; ++i) {
        const auto k = static_cast<std::size_t>(i);
        tr.emplace_back(i, i - 1, h[k - 1]);
        tr.emplace_back(i, i, 2.0 * (h[k - 1] + h[k]));
        tr.emplace_back(i, i + 1, h[k]);
        rhs(i) = 6.0 * (d[k] - d[k - 1]);
    }
    const std::size_t m = h.size();
    tr.emplace_back(n - 1, n - 3, h[m - 1]);
    tr.emplace_back(n - 1, n - 2, -(h[m - 2] + h[m - 1]));
    tr.emplace_back(n - 1, n - 1, h[m - 2]);
    Eigen::SparseMatrix<double> a(n, n);
    a.setFromTriplets(tr.begin(), tr.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(a);
    const Eigen::VectorXd mm = lu.solve(rhs);
    r.a.assign(mm.data(), mm.data() + n);
    r.v.resize(r.t.size());
    for (std::size_t i = 0; i < m; ++i) r.v[i] = d[i] - h[i] * (2.0 * r.a[i] + r.a[i + 1]) / 6.0;
    r.v[m] = d[m - 1] + h[m - 1] * (r.a[m - 1] + 2.0 * r.a[m]) / 6.0;
}

}  // namespace

HeaveRecord parseHeaveRecord(std::string_view text, const std::string& source) {
    const NumericCsv csv = parseNumericCsv(text, source);
    const auto& h = csv.header;
    const bool basic = h.size() == 2 && h[0] == "t_s" && h[1] == "heave_m";
    const bool rates = h.size() == 4 && h[0] == "t_s" && h[1] == "heave_m" &&
                       h[2] == "velocity_m_s" && h[3] == "acceleration_m_s2";
    if (!basic && !rates)
        throw std::invalid_argument(
            shortenForMessage(source) +
            ": the header must be t_s,heave_m or t_s,heave_m,velocity_m_s,acceleration_m_s2");
    if (csv.rows.size() < 4)
        throw std::invalid_argument(shortenForMessage(source) + ": " +
                                    std::to_string(csv.rows.size()) +
                                    " rows; a heave file needs at least 4");
    HeaveRecord r;
    r.ratesGiven = rates;
    const double t0 = csv.rows.front()[0];
    for (std::size_t i = 0; i < csv.rows.size(); ++i) {
        const auto& row = csv.rows[i];
        if (i > 0) {
            const double step = row[0] - csv.rows[i - 1][0];
            if (!(step > 0.0))
                failAt(source, csv.lines[i],
                       "t_s = " + formatValue(row[0]) + " does not increase (line " +
                           std::to_string(csv.lines[i - 1]) + " has " +
                           formatValue(csv.rows[i - 1][0]) + ")");
            if (step > kMaxHeaveGap)
                failAt(source, csv.lines[i],
                       "a gap of " + formatValue(step) + " s after line " +
                           std::to_string(csv.lines[i - 1]) + " (at most " +
                           formatValue(kMaxHeaveGap) + " s between rows)");
        }
        r.t.push_back(row[0] - t0);
        r.z.push_back(row[1]);
        if (rates) {
            r.v.push_back(row[2]);
            r.a.push_back(row[3]);
        }
    }
    if (!rates) splineRates(r);
    return r;
}

HeaveRecord loadHeaveRecord(const std::filesystem::path& path) {
    return parseHeaveRecord(readBoundedFile(path, kMaxHeaveFileBytes, "heave file"), path.string());
}

HeaveSample heaveRecordAt(const HeaveRecord& r, double t) {
    if (t <= 0.0) return {r.z.front(), r.v.front(), r.a.front()};
    if (t >= r.t.back()) return {r.z.back(), r.v.back(), r.a.back()};
    const auto hi = static_cast<std::size_t>(std::upper_bound(r.t.begin(), r.t.end(), t) - r.t.begin());
    const std::size_t i = hi - 1;
    const double h = r.t[hi] - r.t[i];
    const double s = (t - r.t[i]) / h;
    const double dz = r.z[hi] - r.z[i];
    const double v0 = h * r.v[i], v1 = h * r.v[hi];
    const double a0 = h * h * r.a[i], a1 = h * h * r.a[hi];
    const double c0 = r.z[i], c1 = v0, c2 = 0.5 * a0;
    const double c3 = 10.0 * dz - 6.0 * v0 - 4.0 * v1 - 1.5 * a0 + 0.5 * a1;
    const double c4 = -15.0 * dz + 8.0 * v0 + 7.0 * v1 + 1.5 * a0 - a1;
    const double c5 = 6.0 * dz - 3.0 * v0 - 3.0 * v1 - 0.5 * a0 + 0.5 * a1;
    const double z = c0 + s * (c1 + s * (c2 + s * (c3 + s * (c4 + s * c5))));
    const double dzs = c1 + s * (2.0 * c2 + s * (3.0 * c3 + s * (4.0 * c4 + s * 5.0 * c5)));
    const double ddzs = 2.0 * c2 + s * (6.0 * c3 + s * (12.0 * c4 + s * 20.0 * c5));
    return {z, dzs / h, ddzs / (h * h)};
}

}  // namespace heavelab
