// Frequency response of the small-signal model of linear_model.h (docs/model.md, section
// "Small-signal model and frequency response"). For u = Re(U e^{j w t}) the derivatives become
// j w and (j w)^2, so
//
//   H(j w) = C (j w I - A)^-1 (B0 + j w B1 + (j w)^2 B2) + D0 + j w D1,      w = 2 pi f
//
// one complex LU (partial pivoting) per frequency, all outputs from the same solve.
// |H| is in SI output units per SI input unit (N/m, m/m for heave; N/N, m/N for seal_force);
// the phase is arg H in degrees, in (-180, 180] (0 where |H| = 0).
#pragma once

#include <complex>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "model/analysis/linear_model.h"

namespace heavelab {

struct OutputResponse {
    Channel output;
    std::vector<std::complex<double>> h;  // H(j 2 pi f_k)
    std::vector<double> mag;              // |H|, output unit per input unit
    std::vector<double> phaseDeg;         // arg H, degrees in (-180, 180]
};

struct FrequencyResponse {
    Channel input;
    std::vector<double> freqHz;
    std::vector<OutputResponse> outputs;                            // in LinearModel::outputs order
    const OutputResponse* find(std::string_view outputName) const;  // nullptr if absent
};

// Throws std::invalid_argument for an unknown input or a non-positive/non-finite frequency.
FrequencyResponse frequencyResponse(const LinearModel& model, std::string_view input,
                                    std::span<const double> freqHz);
// H of every output at one frequency (complex), in LinearModel::outputs order.
std::vector<std::complex<double>> transferAt(const LinearModel& model, int input, double freqHz);

// n frequencies spaced geometrically from f0 to f1 (end points exact); the CLI default is
// logFrequencyGrid(0.02, 20, 400).
std::vector<double> logFrequencyGrid(double f0, double f1, int n);
inline constexpr double kDefaultFreqMinHz = 0.02;
inline constexpr double kDefaultFreqMaxHz = 20.0;
inline constexpr int kDefaultFreqCount = 400;

// arg z in degrees, in (-180, 180]; 0 for z = 0.
double phaseDegrees(std::complex<double> z);

}  // namespace heavelab
