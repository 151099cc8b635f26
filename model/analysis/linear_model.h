// Small-signal linear model of the drill string / heave compensator linearised about
// the balanced equilibrium (docs/model.md, "Static balance and initial state") with the bit in contact:
//
//   x' = A x + B0 u + B1 u' + B2 u''      y = C x + D0 u + D1 u'
//
// x = the model's states that are live in this configuration, without x1, x2 (heave is the
// input, not a state): x3..x6 (active_on), x7..x14, x15, x16 (sub_on), z1, z2 (tau_d > 0).
// A, B0, B1 are the analytic Jacobian of dynamics.cpp at the equilibrium, with
//   * contact closed:                 F_c = k6 (y_ref - x_b) - c6 v_b            (3.5, D4)
//   * air spring slope:               k_air = kappa p0 A1^2 / V0                   N/m   (14)
//   * seal Coulomb F1, dolly F3:      viscous 4 F/(pi w_d X) on x2 - x8, x2 - x10  N s/m (3.5)
//   * pump loss frp x6|x6|:           c_eq x6, c_eq = 8/(3 pi) frp X w_d          1/s   (6.3)
//   * quadratic mud drag F4, F5:      dropped (zero slope at rest)                       (14)
//   * Pade delay a = tau/2, b = tau^2/12 as in 3.3; active_on, sub_on as in 3.7
// with w_d = 2 pi/heave_T (rad/s) and X = heave_amp (m) unless LinearOptions says otherwise.
// With FrictionLinearisation::kDropped the Coulomb terms and the pump loss are left out instead:
// that is the modal analysis's linearisation (docs/model.md, "Modal analysis").
//
// Inputs (u):  "heave"      vessel heave x1, m; enters through x2 = u' and a_h = u'' too
//                           (air spring, kh, c1 and dolly paths; swash row 3.2: ks2 (ks3 a_h + x2))
//              "seal_force" force on the compensator m1, N, positive up, heave held at zero
// Outputs (y): the signals with a linear form in the signal table (signal_table.h), named by
//              their keys, in its output order: bit_load F_c N, rope_load T2 N, stroke x7 - x1 m,
//              hook_load T3 N, lower_tension T4 N, bit_pos x_b m, and when active rod_end
//              x1 + x5 m (linear model only) and act_force k_h (x1 + x5 - x7) N, with the sub
//              sub_force F_sub N.
// All deviations from the equilibrium, SI units.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include "model/physics/model_setup.h"
#include "model/physics/params.h"
#include "model/physics/signal_table.h"

namespace heavelab {

enum class FrictionLinearisation {
    kDescribingFunction,  // Coulomb and pump loss -> describing-function viscous terms
    kDropped,             // modal analysis: Coulomb friction and the pump's quadratic loss dropped
};

struct LinearOptions {
    FrictionLinearisation friction = FrictionLinearisation::kDescribingFunction;
    // Operating point of the describing functions; default w_d = 2 pi/heave_T, X = heave_amp.
    std::optional<double> omegaD;     // rad/s
    std::optional<double> amplitude;  // m
};

// The modal analysis's linearisation (Coulomb friction and the pump loss dropped): what
// calcModes uses.
inline LinearOptions modalLinearisation() {
    LinearOptions o;
    o.friction = FrictionLinearisation::kDropped;
    return o;
}

// A named input or output channel.
struct Channel {
    std::string name;  // "heave", "bit_load", ...
    std::string unit;  // SI unit of the channel, "m" or "N"
    std::string description;
    std::optional<Sig> signal{};  // the signal-table row of an output; none for inputs, rod_end
};

struct LinearModel {
    std::vector<int> states;              // spec state index (StateIndex) of each x entry
    std::vector<std::string> stateNames;  // "x3", ..., "z2"
    std::vector<Channel> inputs;          // heave, seal_force
    std::vector<Channel> outputs;
    Eigen::MatrixXd A;        // n x n, 1/s and 1/s^2 entries
    Eigen::MatrixXd B0;       // n x m, coefficient of u
    Eigen::MatrixXd B1;       // n x m, coefficient of u'
    Eigen::MatrixXd B2;       // n x m, coefficient of u''
    Eigen::MatrixXd C;        // p x n
    Eigen::MatrixXd D0;       // p x m, coefficient of u
    Eigen::MatrixXd D1;       // p x m, coefficient of u'
    double omegaD = 0;        // describing-function frequency used, rad/s
    double amplitude = 0;     // describing-function amplitude used, m
    double sealDamping = 0;   // c1 + 4 F1/(pi w_d X) as used (c1_eff under linear_seal), N s/m
    double dollyDamping = 0;  // 4 F3/(pi w_d X), N s/m
    double pumpDamping = 0;   // c_eq, 1/s

    int inputIndex(std::string_view name) const;   // -1 if unknown
    int outputIndex(std::string_view name) const;  // -1 if unknown
    int outputIndex(Sig signal) const;             // -1 if not an output here
    int stateIndex(int specState) const;           // row of a spec state in x, -1 if not live
    // Rows of x that belong to the mechanical chain (x7..x16), in order: the block whose
    // eigenvalues are the modes (the feed-forward chain has no feedback from it).
    std::vector<int> mechanicalRows() const;
};

// Throws std::invalid_argument for invalid parameters, an impossible balance (BalanceError),
// or heave_amp = 0 with F1 or F3 > 0 under describing functions (4F/(pi w X) is then infinite).
LinearModel buildLinearModel(const Params& p, const LinearOptions& options = {});

}  // namespace heavelab
