// Welch's power spectral density of a sampled signal: the record cut into segments of L samples
// overlapping by L/2, each segment's mean removed and a Hann window w_n = 0.5 (1 - cos(2 pi n / L))
// applied (periodic form, n = 0 .. L-1); the one-sided density of segment s at f_k = k / (L dt) is
//   P_k = c_k |sum_n w_n y_n e^{-2 pi i k n / L}|^2 dt / sum_n w_n^2,  c_0 = c_{L/2} = 1, else 2,
// in unit^2/Hz, averaged over the segments. Resolution df = 1 / (L dt); by Parseval
// sum_k P_k df is the window-weighted mean square of the mean-removed record, i.e. its variance
// for a stationary signal, and a sine of amplitude A gives a peak of area A^2 / 2.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace heavelab {

struct PsdSettings {
    // Segment length L in samples (>= 8, at most the record); 0 picks defaultSegmentLength().
    std::size_t segmentLength = 0;
};

struct Psd {
    std::vector<double> f;        // Hz, k / (L dt), k = 0 .. L/2
    std::vector<double> density;  // unit^2/Hz, one-sided
    std::size_t segmentLength = 0;
    std::size_t segments = 0;  // segments averaged
    double resolution = 0;     // df = 1 / (L dt), Hz
    double dt = 0;             // sample interval, s
};

// The largest power of two not above n / 4 (so about seven segments at 50 % overlap), at least 8;
// 0 when n < 8.
std::size_t defaultSegmentLength(std::size_t n);
// The power-of-two segment length whose resolution 1 / (L dt) is at most df (L >= 8).
std::size_t segmentLengthForResolution(double df, double dt);
// Throws std::invalid_argument (naming the segment length, the record length and the allowed
// range) when the record is shorter than one segment or dt is not positive.
Psd welchPsd(std::span<const double> y, double dt, const PsdSettings& settings = {});
// One sentence stating how the spectrum was estimated: window, overlap, segment, resolution.
std::string describePsd(const Psd& psd);

// The CSV unit token of an SI unit squared: "N" -> "N2", "m/s" -> "m2_per_s2".
std::string psdUnitToken(std::string_view siUnit);

}  // namespace heavelab
