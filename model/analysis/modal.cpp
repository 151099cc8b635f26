// Linearised modal analysis; equations in modal.h. The matrix is the
// mechanical block of the small-signal model of linear_model.h (same Jacobian as the integrator).
#include "model/analysis/modal.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "model/physics/state.h"

namespace heavelab {

double subLocalFrequency(const Params& p) {
    return std::sqrt((p[P::k_bs] + p[P::k6]) / p[P::m_bs]);  // eq. (10)
}

ModalResult calcModes(const LinearModel& lm) {
    // The mechanical block of A: x5 (and the heave) held at zero, i.e. "heave and actuator rod
    // fixed"; the feed-forward chain does not feed back, so these are also eigenvalues of A.
    const std::vector<int> rows = lm.mechanicalRows();
    const auto n2 = static_cast<Eigen::Index>(rows.size());
    Eigen::MatrixXd mech(n2, n2);
    for (Eigen::Index r = 0; r < n2; ++r)
        for (Eigen::Index k = 0; k < n2; ++k)
            mech(r, k) = lm.A(rows[static_cast<std::size_t>(r)], rows[static_cast<std::size_t>(k)]);
    Eigen::EigenSolver<Eigen::MatrixXd> es(mech);

    // displacement states (x7, x9, ...) are the even spec indices of the mechanical block
    static constexpr std::array<const char*, 5> kDofNames{
        "x7 compensator", "x9 travelling block", "x11 upper string", "x13 lower string",
        "x15 sub and bit"};
    ModalResult r;
    std::vector<Eigen::Index> posRows;
    for (Eigen::Index k = 0; k < n2; ++k) {
        const int s = lm.states[static_cast<std::size_t>(rows[static_cast<std::size_t>(k)])];
        if ((s - kX7CompPos) % 2 == 0) {
            posRows.push_back(k);
            r.dofNames.emplace_back(kDofNames[static_cast<std::size_t>((s - kX7CompPos) / 2)]);
        }
    }
    const auto n = static_cast<Eigen::Index>(posRows.size());
    for (Eigen::Index i = 0; i < n2; ++i) {
        const std::complex<double> lam = es.eigenvalues()(i);
        if (lam.imag() <= 0.0) continue;
        Mode mode;
        mode.freqHz = std::abs(lam) / (2.0 * std::numbers::pi);
        mode.damping = -lam.real() / std::abs(lam);
        // displacement part of the eigenvector, rotated so the largest entry is real, scaled to 1
        Eigen::VectorXcd v(n);
        for (Eigen::Index j = 0; j < n; ++j)
            v(j) = es.eigenvectors()(posRows[static_cast<std::size_t>(j)], i);
        Eigen::Index imax = 0;
        v.cwiseAbs().maxCoeff(&imax);
        const std::complex<double> ref = v(imax);
        for (Eigen::Index j = 0; j < n; ++j) mode.shape.push_back((v(j) / ref).real());
        r.modes.push_back(std::move(mode));
    }
    std::sort(r.modes.begin(), r.modes.end(),
              [](const Mode& a, const Mode& b) { return a.freqHz < b.freqHz; });
    return r;
}

ModalResult calcModes(const Params& p) {
    // Coulomb friction and quadratic losses dropped, contact closed, k_air; c1 is the
    // model's effective viscous seal damping (c1_eff with linear_seal)
    ModalResult r = calcModes(buildLinearModel(p, modalLinearisation()));
    r.omegaBs = p.flag(P::sub_on) ? subLocalFrequency(p) : 0.0;
    return r;
}

}  // namespace heavelab
