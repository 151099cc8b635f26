// Welch's power spectral density (Hann window, 50 % overlap, mean removed per segment); the
// definitions are in psd.h. The transforms use Eigen's FFT (kissfft), as the metrics do.
#include "model/analysis/psd.h"

#include <unsupported/Eigen/FFT>

#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>
#include <stdexcept>

namespace heavelab {
namespace {

constexpr std::size_t kMinSegment = 8;

std::string formatG(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

}  // namespace

std::size_t defaultSegmentLength(std::size_t n) {
    if (n < kMinSegment) return 0;
    std::size_t l = kMinSegment;
    while (2 * l <= n / 4) l *= 2;
    return l;
}

std::size_t segmentLengthForResolution(double df, double dt) {
    std::size_t l = kMinSegment;
    // 1 / (L dt) <= df  <=>  L >= 1 / (df dt); the cap keeps a silly df from looping forever
    while (static_cast<double>(l) * dt * df < 1.0 && l < (std::size_t{1} << 40)) l *= 2;
    return l;
}

Psd welchPsd(std::span<const double> y, double dt, const PsdSettings& settings) {
    if (!(dt > 0)) throw std::invalid_argument("PSD sample interval must be positive");
    const std::size_t n = y.size();
    const std::size_t l =
        settings.segmentLength != 0 ? settings.segmentLength : defaultSegmentLength(n);
    if (l < kMinSegment || l > n)
        throw std::invalid_argument("PSD segment of " + std::to_string(l) +
                                    " samples does not fit the record of " + std::to_string(n) +
                                    " samples (allowed " + std::to_string(kMinSegment) +
                                    " .. record length)");
    std::vector<double> w(l);
    double w2 = 0;
    for (std::size_t i = 0; i < l; ++i) {
        w[i] = 0.5 * (1.0 - std::cos(2.0 * std::numbers::pi * static_cast<double>(i) /
                                     static_cast<double>(l)));
        w2 += w[i] * w[i];
    }
    Psd out;
    out.segmentLength = l;
    out.dt = dt;
    out.resolution = 1.0 / (static_cast<double>(l) * dt);
    const std::size_t bins = l / 2 + 1;
    out.f.resize(bins);
    for (std::size_t k = 0; k < bins; ++k) out.f[k] = static_cast<double>(k) * out.resolution;
    out.density.assign(bins, 0.0);

    Eigen::FFT<double> fft;
    fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    std::vector<double> seg(l);
    std::vector<std::complex<double>> spec(bins);
    const std::size_t hop = l / 2;
    for (std::size_t start = 0; start + l <= n; start += hop) {
        double mean = 0;
        for (std::size_t i = 0; i < l; ++i) mean += y[start + i];
        mean /= static_cast<double>(l);
        for (std::size_t i = 0; i < l; ++i) seg[i] = (y[start + i] - mean) * w[i];
        fft.fwd(spec.data(), seg.data(), static_cast<Eigen::Index>(l));
        for (std::size_t k = 0; k < bins; ++k) out.density[k] += std::norm(spec[k]);
        ++out.segments;
    }
    const double scale = dt / (w2 * static_cast<double>(out.segments));
    for (std::size_t k = 0; k < bins; ++k) {
        const bool edge = k == 0 || (l % 2 == 0 && k == l / 2);
        out.density[k] *= (edge ? 1.0 : 2.0) * scale;
    }
    return out;
}

std::string describePsd(const Psd& psd) {
    return "Welch PSD: Hann window, 50 % overlap, " + std::to_string(psd.segmentLength) +
           "-sample segments (" + formatG(static_cast<double>(psd.segmentLength) * psd.dt) +
           " s), " + std::to_string(psd.segments) + " averaged, resolution " +
           formatG(psd.resolution) + " Hz";
}

std::string psdUnitToken(std::string_view siUnit) {
    const auto slash = siUnit.find('/');
    if (slash == std::string_view::npos) return std::string(siUnit) + "2";
    return std::string(siUnit.substr(0, slash)) + "2_per_" + std::string(siUnit.substr(slash + 1)) +
           "2";
}

}  // namespace heavelab
