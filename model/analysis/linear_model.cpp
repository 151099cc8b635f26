// Small-signal linear model; equations and linearisation choices in linear_model.h.
// A, B0, B1 come from calcJacobian (dynamics.cpp) so the linear model, the modal table and the
// integrator's Newton matrix are one and the same set of partial derivatives.
#include "model/analysis/linear_model.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "model/physics/dynamics.h"
#include "model/physics/signal_table.h"
#include "model/physics/state.h"

namespace heavelab {
namespace {

constexpr int kN = static_cast<int>(kStateSize);

// One output: its channel and its linear form (row over the full state, heave terms for D0, D1).
struct OutputDef {
    Channel channel;
    LinearForm form;
};

const char* stateName(int i) {
    static constexpr std::array<const char*, kStateSize> kNames{
        "x1",  "x2",  "x3",  "x4",  "x5",  "x6",  "x7",  "x8", "x9",
        "x10", "x11", "x12", "x13", "x14", "x15", "x16", "z1", "z2"};
    return kNames[static_cast<std::size_t>(i)];
}

// The actuator rod end x1 + x5 (absolute) is an output of the linear model only: the trajectory
// records the extension x5 relative to the vessel. It takes the output slot the signal table
// leaves free for it.
constexpr int kRodEndOutput = 6;

// The signal table's rows that have a linear form live in this configuration, plus the rod end,
// in the table's output order.
std::vector<OutputDef> outputDefs(const ModelConstants& c) {
    std::vector<std::pair<int, OutputDef>> slots;
    for (const SignalSpec& s : signalTable()) {
        if (s.linearise == nullptr) continue;
        OutputDef def{{std::string(s.key), std::string(s.unit), std::string(s.label), s.id}, {}};
        if (s.linearise(c, def.form)) slots.emplace_back(s.linearOutput, std::move(def));
    }
    if (c.active) {
        OutputDef rod{{"rod_end", "m", "actuator rod end x1 + x5 (absolute)"}, {}};
        rod.form.row[kX5ActPos] = 1.0;
        rod.form.heave = 1.0;
        slots.emplace_back(kRodEndOutput, std::move(rod));
    }
    std::sort(slots.begin(), slots.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<OutputDef> out;
    for (auto& [slot, def] : slots) out.push_back(std::move(def));
    return out;
}

}  // namespace

int LinearModel::inputIndex(std::string_view name) const {
    for (std::size_t i = 0; i < inputs.size(); ++i)
        if (inputs[i].name == name) return static_cast<int>(i);
    return -1;
}

int LinearModel::outputIndex(std::string_view name) const {
    for (std::size_t i = 0; i < outputs.size(); ++i)
        if (outputs[i].name == name) return static_cast<int>(i);
    return -1;
}

int LinearModel::outputIndex(Sig signal) const {
    for (std::size_t i = 0; i < outputs.size(); ++i)
        if (outputs[i].signal == signal) return static_cast<int>(i);
    return -1;
}

int LinearModel::stateIndex(int specState) const {
    const auto it = std::find(states.begin(), states.end(), specState);
    return it == states.end() ? -1 : static_cast<int>(it - states.begin());
}

std::vector<int> LinearModel::mechanicalRows() const {
    std::vector<int> rows;
    for (std::size_t i = 0; i < states.size(); ++i)
        if (states[i] >= kX7CompPos && states[i] <= kX16SubVel) rows.push_back(static_cast<int>(i));
    return rows;
}

LinearModel buildLinearModel(const Params& p, const LinearOptions& options) {
    const ModelConstants c = buildModelConstants(p);
    LinearModel m;
    m.omegaD = options.omegaD.value_or(2.0 * std::numbers::pi / p[P::heave_T]);
    m.amplitude = options.amplitude.value_or(p[P::heave_amp]);
    const bool df = options.friction == FrictionLinearisation::kDescribingFunction;

    // Describing-function viscous equivalents (as linear_seal does for F1).
    // c.F1 is already 0 under linear_seal, whose equivalent is inside c.c1.
    double c1Df = 0.0, c3Df = 0.0;
    if (df && (c.F1 > 0.0 || c.F3 > 0.0)) {
        if (!(m.amplitude > 0.0) || !(m.omegaD > 0.0))
            throw std::invalid_argument(
                "parameter 'heave_amp' = " + formatValue(m.amplitude) +
                " m: the small-signal model needs heave_amp > 0 (allowed range (0, 5] m) while "
                "F1 or F3 > 0, because their describing-function damping 4*F/(pi*omega*X) is "
                "infinite at X = 0");
        c1Df = 4.0 * c.F1 / (std::numbers::pi * m.omegaD * m.amplitude);
        c3Df = 4.0 * c.F3 / (std::numbers::pi * m.omegaD * m.amplitude);
    }
    const double cEq = df ? 8.0 / (3.0 * std::numbers::pi) * c.frp * m.amplitude * m.omegaD : 0.0;
    m.sealDamping = c.c1 + c1Df;
    m.dollyDamping = c3Df;
    m.pumpDamping = c.active ? cEq : 0.0;

    // Jacobian at the equilibrium with the non-smooth terms taken out: tanh(v/v_eps) would give
    // the sticking slope F/v_eps, and |x6|, |x12|, |x14| vanish at rest anyway.
    ModelConstants lc = c;
    lc.F1 = 0.0;
    lc.F3 = 0.0;
    lc.frp = 0.0;
    lc.depth.F4 = 0.0;
    lc.depth.F5 = 0.0;
    // contact closed whatever y_ref_offset says (the balanced penetration is W/k6 > 0)
    lc.yRef = c.bal.bitPos + c.W / c.k6;
    const StateArray x0 = equilibriumState(lc, 0.0, 0.0);
    std::array<double, kStateSize * kStateSize> jac{};
    calcJacobian(lc, x0.data(), jac.data());
    // jacAt(row, col) = d f_row / d x_col, column-major as calcJacobian writes it
    auto jacAt = [&jac](int row, int col) -> double& {
        return jac[static_cast<std::size_t>(col) * kStateSize + static_cast<std::size_t>(row)];
    };
    jacAt(kX8CompVel, kX2HeaveVel) += c1Df * c.invM1;
    jacAt(kX8CompVel, kX8CompVel) -= c1Df * c.invM1;
    jacAt(kX10BlockVel, kX2HeaveVel) += c3Df * c.invM2;
    jacAt(kX10BlockVel, kX10BlockVel) -= c3Df * c.invM2;
    if (c.active) jacAt(kX6ActVel, kX6ActVel) -= cEq / c.mp;

    // live states: heave is the input; frozen states of switched-off options are left out
    for (int i = kX3Swash; i < kN; ++i) {
        const bool actuator = i <= kX6ActVel;
        const bool sub = i == kX15SubPos || i == kX16SubVel;
        const bool pade = i == kZ1Pade || i == kZ2Pade;
        if ((actuator && !c.active) || (sub && !c.sub) || (pade && !c.pade)) continue;
        m.states.push_back(i);
        m.stateNames.emplace_back(stateName(i));
    }
    const auto n = static_cast<Eigen::Index>(m.states.size());
    m.A.resize(n, n);
    for (Eigen::Index r = 0; r < n; ++r)
        for (Eigen::Index k = 0; k < n; ++k)
            m.A(r, k) =
                jacAt(m.states[static_cast<std::size_t>(r)], m.states[static_cast<std::size_t>(k)]);

    m.inputs = {{"heave", "m", "vessel heave x1"},
                {"seal_force", "N", "force on the compensator m1, positive up (heave at zero)"}};
    m.B0 = Eigen::MatrixXd::Zero(n, 2);
    m.B1 = Eigen::MatrixXd::Zero(n, 2);
    m.B2 = Eigen::MatrixXd::Zero(n, 2);
    for (Eigen::Index r = 0; r < n; ++r) {
        const int s = m.states[static_cast<std::size_t>(r)];
        m.B0(r, 0) = jacAt(s, kX1HeavePos);  // k_h, k_air on m1
        m.B1(r, 0) = jacAt(s, kX2HeaveVel);  // c1 (+ seal DF), dolly DF, ks1 ks2/ms on the swash
    }
    // a_h enters only the swash row (3.2): ks1 ks2 ks3 a_h / ms
    if (c.active)
        m.B2(m.stateIndex(kX4SwashRate), 0) =
            c.sensorFault ? c.ks1 * c.ks2 * c.ks3 * c.sensorGain / c.ms : c.ks1 * c.ks2 * c.ks3 / c.ms;
    m.B0(m.stateIndex(kX8CompVel), 1) = c.invM1;

    const auto defs = outputDefs(c);
    const auto np = static_cast<Eigen::Index>(defs.size());
    m.C = Eigen::MatrixXd::Zero(np, n);
    m.D0 = Eigen::MatrixXd::Zero(np, 2);
    m.D1 = Eigen::MatrixXd::Zero(np, 2);
    for (Eigen::Index o = 0; o < np; ++o) {
        const auto& def = defs[static_cast<std::size_t>(o)];
        m.outputs.push_back(def.channel);
        for (Eigen::Index k = 0; k < n; ++k)
            m.C(o, k) = def.form.row[static_cast<std::size_t>(m.states[static_cast<std::size_t>(k)])];
        m.D0(o, 0) = def.form.heave;
        m.D1(o, 0) = def.form.heaveVel;
    }
    return m;
}

}  // namespace heavelab
