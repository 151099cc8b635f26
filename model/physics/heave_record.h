// Measured vessel heave (heave_type = file): a time series t [s], heave [m], optionally velocity
// [m/s] and acceleration [m/s^2], e.g. logged by a motion reference unit (docs/model.md, section
// "Measured heave").
// Run time 0 is the file's first row. Between rows, position, velocity and acceleration come
// from one C2 quintic Hermite interpolant through (z_i, v_i, a_i) at the rows, on [t_i, t_i+1],
// s = (t - t_i)/h:
//   z = c0 + c1 s + ... + c5 s^5, c0 = z_i, c1 = h v_i, c2 = h^2 a_i/2,
//   c3 = 10 dz - 6h v_i - 4h v_i+1 - 1.5h^2 a_i + 0.5h^2 a_i+1,
//   c4 = -15 dz + 8h v_i + 7h v_i+1 + 1.5h^2 a_i - h^2 a_i+1,
//   c5 = 6 dz - 3h v_i - 3h v_i+1 - 0.5h^2 a_i + 0.5h^2 a_i+1,   dz = z_i+1 - z_i.
// Without the velocity and acceleration columns, v_i and a_i are those of the not-a-knot cubic
// spline through the positions (C2 itself, so the acceleration stays continuous).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "model/physics/heave.h"

namespace heavelab {

struct HeaveRecord {
    std::vector<double> t;  // s, from the first row (t[0] = 0), strictly increasing
    std::vector<double> z;  // m
    std::vector<double> v;  // m/s (the file's, or the spline's)
    std::vector<double> a;  // m/s^2 (the file's, or the spline's)
    bool ratesGiven = false;  // the file had the velocity and acceleration columns
    double duration() const { return t.back(); }
    bool operator==(const HeaveRecord&) const = default;
};

// Longest step between two rows: a wave of 3 s (the shortest heave_T) needs rows closer than a
// third of its period to be resolved at all.
inline constexpr double kMaxHeaveGap = 1.0;  // s
inline constexpr std::size_t kMaxHeaveFileBytes = 256 * 1024 * 1024;

// Header t_s,heave_m or t_s,heave_m,velocity_m_s,acceleration_m_s2. Throws
// std::invalid_argument naming the source and the line: another header, fewer than 4 rows,
// a time that does not increase, a step longer than kMaxHeaveGap, a cell that is not a number.
HeaveRecord parseHeaveRecord(std::string_view text, const std::string& source);
HeaveRecord loadHeaveRecord(const std::filesystem::path& path);

// Position, velocity, acceleration at t (s); the end rows are held outside [0, duration].
HeaveSample heaveRecordAt(const HeaveRecord& r, double t);

}  // namespace heavelab
