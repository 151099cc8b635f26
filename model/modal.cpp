// Linearised modal analysis of model-spec section 14; equations in modal.h.
#include "modal.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace heavelab {

double subLocalFrequency(const Params& p) {
    return std::sqrt((p[P::k_bs] + p[P::k6]) / p[P::m_bs]);  // eq. (10)
}

ModalResult calcModes(const Params& p) {
    const ModelConstants c = buildModelConstants(p);
    const auto& d = c.depth;
    const int n = c.sub ? 5 : 4;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n);
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(n, n);
    auto link = [](Eigen::MatrixXd& A, int i, int j, double v) {
        A(i, i) += v;
        A(j, j) += v;
        A(i, j) -= v;
        A(j, i) -= v;
    };
    auto ground = [](Eigen::MatrixXd& A, int i, double v) { A(i, i) += v; };

    // linearisation: Coulomb friction and quadratic drag dropped, contact closed (spec 14);
    // c1 is the model's effective viscous seal damping (c1_eff with linear_seal)
    Eigen::VectorXd mass(n);
    mass.head(4) << c.m1, c.m2, d.m3 + d.m5, d.m4 + d.m6;
    if (c.sub) mass(4) = c.mbs;

    ground(K, 0, (c.active ? c.kh : 0.0) + c.bal.kAir);
    link(K, 0, 1, c.k2);
    link(K, 1, 2, d.k3);
    link(K, 2, 3, d.k4);
    ground(C, 0, c.c1);
    link(C, 0, 1, c.c2);
    ground(C, 2, d.c3);
    ground(C, 3, d.c4);
    const int bit = c.sub ? 4 : 3;
    if (c.sub) {
        link(K, 3, 4, c.kbs);
        link(C, 3, 4, c.Fbs);
    }
    ground(K, bit, c.k6);
    ground(C, bit, c.c6);

    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    const Eigen::MatrixXd Minv = mass.cwiseInverse().asDiagonal();
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -Minv * K;
    A.bottomRightCorner(n, n) = -Minv * C;
    Eigen::EigenSolver<Eigen::MatrixXd> es(A);

    ModalResult r;
    r.dofNames = {"x7 compensator", "x9 travelling block", "x11 upper string", "x13 lower string"};
    if (c.sub) r.dofNames.emplace_back("x15 sub and bit");
    for (int i = 0; i < 2 * n; ++i) {
        const std::complex<double> lam = es.eigenvalues()(i);
        if (lam.imag() <= 0.0) continue;
        Mode mode;
        mode.freqHz = std::abs(lam) / (2.0 * std::numbers::pi);
        mode.damping = -lam.real() / std::abs(lam);
        // displacement part of the eigenvector, rotated so the largest entry is real, scaled to 1
        Eigen::VectorXcd v = es.eigenvectors().col(i).head(n);
        Eigen::Index imax = 0;
        v.cwiseAbs().maxCoeff(&imax);
        const std::complex<double> ref = v(imax);
        for (int j = 0; j < n; ++j) mode.shape.push_back((v(j) / ref).real());
        r.modes.push_back(std::move(mode));
    }
    std::sort(r.modes.begin(), r.modes.end(),
              [](const Mode& a, const Mode& b) { return a.freqHz < b.freqHz; });
    r.omegaBs = c.sub ? subLocalFrequency(p) : 0.0;
    return r;
}

}  // namespace heavelab
