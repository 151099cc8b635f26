// Frequency response H(j w) = C (j w I - A)^-1 (B0 + j w B1 + (j w)^2 B2) + D0 + j w D1;
// see frequency_response.h.
#include "model/analysis/frequency_response.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace heavelab {
namespace {

using Cd = std::complex<double>;

void checkFrequency(double f) {
    if (!(f > 0.0) || !std::isfinite(f))
        throw std::invalid_argument("frequency " + formatValue(f) +
                                    " Hz: frequencies must be finite and > 0 Hz");
}

// Solve one frequency into out (p entries); lu and work are reused between calls.
void solveAt(const LinearModel& m, int input, double f, Eigen::MatrixXcd& sys,
             Eigen::VectorXcd& rhs, Eigen::PartialPivLU<Eigen::MatrixXcd>& lu, Cd* out) {
    const Cd s(0.0, 2.0 * std::numbers::pi * f);
    const auto n = m.A.rows();
    sys = -m.A.cast<Cd>();
    sys.diagonal().array() += s;
    rhs = m.B0.col(input).cast<Cd>() + s * m.B1.col(input).cast<Cd>() +
          (s * s) * m.B2.col(input).cast<Cd>();
    Eigen::VectorXcd x(n);
    if (n > 0) {
        lu.compute(sys);
        x = lu.solve(rhs);
    }
    const Eigen::VectorXcd y = m.C * x;  // real C times complex x (Eigen promotes)
    for (Eigen::Index o = 0; o < m.C.rows(); ++o)
        out[o] = y(o) + m.D0(o, input) + s * m.D1(o, input);
}

}  // namespace

const OutputResponse* FrequencyResponse::find(std::string_view outputName) const {
    for (const auto& o : outputs)
        if (o.output.name == outputName) return &o;
    return nullptr;
}

double phaseDegrees(std::complex<double> z) {
    if (z == Cd{}) return 0.0;
    double deg = std::arg(z) * (180.0 / std::numbers::pi);
    if (deg <= -180.0) deg += 360.0;  // arg is in [-pi, pi]; the interval is (-180, 180]
    if (deg > 180.0) deg -= 360.0;    // rounding of pi * 180/pi
    return deg;
}

std::vector<Cd> transferAt(const LinearModel& model, int input, double freqHz) {
    if (input < 0 || input >= static_cast<int>(model.inputs.size()))
        throw std::invalid_argument("input index out of range");
    checkFrequency(freqHz);
    Eigen::MatrixXcd sys;
    Eigen::VectorXcd rhs;
    Eigen::PartialPivLU<Eigen::MatrixXcd> lu(model.A.rows());
    std::vector<Cd> out(static_cast<std::size_t>(model.C.rows()));
    solveAt(model, input, freqHz, sys, rhs, lu, out.data());
    return out;
}

FrequencyResponse frequencyResponse(const LinearModel& model, std::string_view input,
                                    std::span<const double> freqHz) {
    const int in = model.inputIndex(input);
    if (in < 0) {
        std::string names;
        for (const auto& c : model.inputs) names += (names.empty() ? "" : ", ") + c.name;
        throw std::invalid_argument("unknown input '" + std::string(input) + "' (inputs: " + names +
                                    ")");
    }
    for (double f : freqHz) checkFrequency(f);
    FrequencyResponse r;
    r.input = model.inputs[static_cast<std::size_t>(in)];
    r.freqHz.assign(freqHz.begin(), freqHz.end());
    const std::size_t nf = freqHz.size();
    const auto np = static_cast<std::size_t>(model.C.rows());
    r.outputs.resize(np);
    for (std::size_t o = 0; o < np; ++o) {
        r.outputs[o].output = model.outputs[o];
        r.outputs[o].h.resize(nf);
        r.outputs[o].mag.resize(nf);
        r.outputs[o].phaseDeg.resize(nf);
    }
    Eigen::MatrixXcd sys;
    Eigen::VectorXcd rhs;
    Eigen::PartialPivLU<Eigen::MatrixXcd> lu(model.A.rows());
    std::vector<Cd> h(np);
    for (std::size_t k = 0; k < nf; ++k) {
        solveAt(model, in, freqHz[k], sys, rhs, lu, h.data());
        for (std::size_t o = 0; o < np; ++o) {
            r.outputs[o].h[k] = h[o];
            r.outputs[o].mag[k] = std::abs(h[o]);
            r.outputs[o].phaseDeg[k] = phaseDegrees(h[o]);
        }
    }
    return r;
}

std::vector<double> logFrequencyGrid(double f0, double f1, int n) {
    if (!(f0 > 0.0) || !(f1 > 0.0) || !std::isfinite(f0) || !std::isfinite(f1) || n < 1)
        throw std::invalid_argument("a log frequency grid needs 0 < f0, f1 and n >= 1");
    std::vector<double> f(static_cast<std::size_t>(n));
    const double l0 = std::log(f0);
    const double l1 = std::log(f1);
    for (int i = 0; i < n; ++i) {
        const double t = n == 1 ? 0.0 : static_cast<double>(i) / (n - 1);
        f[static_cast<std::size_t>(i)] = std::exp(l0 + t * (l1 - l0));
    }
    f.front() = f0;  // end points exactly as asked
    if (n > 1) f.back() = f1;
    return f;
}

}  // namespace heavelab
