// Linearised modal analysis (Eigen; docs/model.md, section "Modal analysis").
//   q = [x7, x9, x11, x13 (, x15)], M = diag(m1, m2, m3 + m5, m4 + m6 (, m_bs)),
//   K: x7-ground k_h*active + k_air, x7-x9 k2, x9-x11 k3, x11-x13 k4, x13-ground k6
//      (with sub: x13-x15 k_bs, x15-ground k6); C: same pattern with c1, c2, c3, c4, c6, F_bs.
//   A = [[0, I], [-M^-1 K, -M^-1 C]];  f_n = |lambda|/(2 pi),  zeta = -Re(lambda)/|lambda|.
// A is taken from the small-signal model (linear_model.h): its mechanical block (x7..x16, states
// interleaved position/velocity, x5 and heave held at zero) is exactly this matrix, reordered.
// Impedance sub local frequency, paper eq. (10): omega_bs = sqrt((k_bs + k6)/m_bs), rad/s.
#pragma once

#include <string>
#include <vector>

#include "model/analysis/linear_model.h"
#include "model/physics/model_setup.h"
#include "model/physics/params.h"

namespace heavelab {

struct Mode {
    double freqHz = 0;
    double damping = 0;            // zeta
    std::vector<double> shape;     // real part of the displacement eigenvector, max-abs = 1
};

struct ModalResult {
    std::vector<std::string> dofNames;  // "x7 compensator", ...
    std::vector<Mode> modes;            // sorted by frequency
    double omegaBs = 0;                 // eq. (10), rad/s (0 without sub parameters)
};

// The modal-analysis modes: buildLinearModel(p), FrictionLinearisation::kDropped, mechanical block.
ModalResult calcModes(const Params& p);
// Modes of the mechanical block of any linear model (e.g. with describing-function friction).
// omegaBs is left 0.
ModalResult calcModes(const LinearModel& model);
double subLocalFrequency(const Params& p);  // omega_bs, rad/s

}  // namespace heavelab
