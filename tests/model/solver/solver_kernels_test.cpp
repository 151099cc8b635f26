// The integrator's speed kernels against independent references:
// * the fast serial N_Vector operations (model/serial_vector_ops) give bit for bit what
//   SUNDIALS' stock serial N_Vector gives, for every operation CVODE uses, with its special
//   coefficients (+-1, a == b, a == -b, 0) and with the output vector aliasing an input, for
//   the baseline and (where the CPU has it) the AVX2 kernels, at the state's length and others;
// * the Newton-matrix solver (model/newton_solver) solves M = I - gamma J of the model's own
//   Jacobians like Eigen's full-pivoting LU, also when the pattern changes (lift-off, a new
//   Jacobian), when an eliminated row loses its unit diagonal under the same Jacobian, for a
//   matrix without the model's structure and for another size, and reports a singular M.
#include <gtest/gtest.h>

#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "model/physics/dynamics.h"
#include "model/physics/model_setup.h"
#include "model/solver/newton_solver.h"
#include "model/io/scenario.h"
#include "model/solver/serial_vector_ops.h"
#include "model/physics/state.h"

using namespace heavelab;

namespace {

struct Context {
    SUNContext ctx = nullptr;
    Context() { SUNContext_Create(nullptr, &ctx); }
    ~Context() { SUNContext_Free(&ctx); }
};

// A stock serial vector and a fast one holding the same numbers.
struct VectorPair {
    N_Vector stock, fast;
    VectorPair(sunindextype n, SUNContext ctx, VectorKernels k)
        : stock(N_VNew_Serial(n, ctx)), fast(N_VNew_Serial(n, ctx)) {
        installFastVectorOps(fast, k);
    }
    ~VectorPair() {
        N_VDestroy(stock);
        N_VDestroy(fast);
    }
    VectorPair(const VectorPair&) = delete;
    VectorPair& operator=(const VectorPair&) = delete;
    void fill(std::mt19937_64& rng) {
        std::uniform_real_distribution<double> mant(-1.0, 1.0);
        std::uniform_int_distribution<int> expo(-12, 6);
        for (sunindextype i = 0; i < N_VGetLength(stock); ++i) {
            const double v = std::ldexp(mant(rng), expo(rng));
            NV_Ith_S(stock, i) = v;
            NV_Ith_S(fast, i) = v;
        }
    }
    bool same() const {
        return std::memcmp(NV_DATA_S(stock), NV_DATA_S(fast),
                           sizeof(double) * static_cast<std::size_t>(N_VGetLength(stock))) == 0;
    }
};

std::vector<VectorKernels> availableKernels() {
    std::vector<VectorKernels> out{VectorKernels::kBaseline};
    if (vectorKernelsAvailable(VectorKernels::kAvx2)) out.push_back(VectorKernels::kAvx2);
    return out;
}

const double kCoefficients[] = {1.0, -1.0, 0.0, 0.3, -0.7, 2.5, -2.5, 1e-9};

class VectorOps : public ::testing::TestWithParam<std::tuple<VectorKernels, int>> {
protected:
    Context c;
    std::mt19937_64 rng{20261215};
    VectorKernels kernels() const { return std::get<0>(GetParam()); }
    sunindextype length() const { return std::get<1>(GetParam()); }
    std::string where() const {
        return std::string(vectorKernelsName(kernels())) + ", n = " + std::to_string(length());
    }
};

}  // namespace

TEST_P(VectorOps, LinearSumEqualsStockForEveryCoefficientCaseAndAlias) {
    VectorPair x(length(), c.ctx, kernels()), y(length(), c.ctx, kernels()),
        z(length(), c.ctx, kernels());
    int cases = 0;
    for (double a : kCoefficients) {
        for (double b : kCoefficients) {
            for (int alias = 0; alias < 3; ++alias) {  // z separate, z = x, z = y
                x.fill(rng);
                y.fill(rng);
                VectorPair& out = alias == 0 ? z : alias == 1 ? x : y;
                N_VLinearSum(a, x.stock, b, y.stock, out.stock);
                N_VLinearSum(a, x.fast, b, y.fast, out.fast);
                ASSERT_TRUE(out.same()) << where() << ": a = " << a << ", b = " << b
                                        << ", alias " << alias;
                ++cases;
            }
        }
    }
    EXPECT_EQ(cases, 8 * 8 * 3);
}

TEST_P(VectorOps, ElementwiseOperationsAndNormsEqualStock) {
    VectorPair x(length(), c.ctx, kernels()), z(length(), c.ctx, kernels()),
        w(length(), c.ctx, kernels());
    for (double k : kCoefficients) {
        x.fill(rng);
        N_VScale(k, x.stock, z.stock);
        N_VScale(k, x.fast, z.fast);
        ASSERT_TRUE(z.same()) << where() << ": scale " << k;
        N_VScale(k, x.stock, x.stock);  // in place
        N_VScale(k, x.fast, x.fast);
        ASSERT_TRUE(x.same()) << where() << ": scale in place " << k;
        N_VConst(k, z.stock);
        N_VConst(k, z.fast);
        ASSERT_TRUE(z.same()) << where() << ": const " << k;
        x.fill(rng);
        N_VAddConst(x.stock, k, z.stock);
        N_VAddConst(x.fast, k, z.fast);
        ASSERT_TRUE(z.same()) << where() << ": addconst " << k;
    }
    x.fill(rng);
    N_VAbs(x.stock, z.stock);
    N_VAbs(x.fast, z.fast);
    ASSERT_TRUE(z.same()) << where() << ": abs";
    N_VInv(x.stock, z.stock);
    N_VInv(x.fast, z.fast);
    ASSERT_TRUE(z.same()) << where() << ": inv";
    for (int r = 0; r < 20; ++r) {
        x.fill(rng);
        w.fill(rng);
        const double s0 = N_VWrmsNorm(x.stock, w.stock), s1 = N_VWrmsNorm(x.fast, w.fast);
        ASSERT_EQ(std::memcmp(&s0, &s1, sizeof s0), 0) << where() << ": wrms " << s0 << " " << s1;
        const double q0 = N_VWSqrSumLocal(x.stock, w.stock), q1 = N_VWSqrSumLocal(x.fast, w.fast);
        ASSERT_EQ(std::memcmp(&q0, &q1, sizeof q0), 0) << where() << ": wsqrsum";
    }
}

TEST_P(VectorOps, FusedOperationsEqualTheStockFallbacks) {
    constexpr int kVec = 6;  // q + 1 at CVODE's maximum BDF order
    std::vector<std::unique_ptr<VectorPair>> xs, ys;
    for (int i = 0; i < kVec; ++i) {
        xs.push_back(std::make_unique<VectorPair>(length(), c.ctx, kernels()));
        ys.push_back(std::make_unique<VectorPair>(length(), c.ctx, kernels()));
    }
    VectorPair z(length(), c.ctx, kernels());
    std::uniform_int_distribution<int> pick(0, 7);
    for (int round = 0; round < 30; ++round) {
        for (auto& v : xs) v->fill(rng);
        for (auto& v : ys) v->fill(rng);
        double coef[kVec];
        for (double& k : coef) k = kCoefficients[pick(rng)];
        const int nvec = 1 + round % kVec;
        const int alias = round % 3;  // z separate, z = xs[0], z = xs[last]
        std::vector<N_Vector> xS, xF;
        for (int i = 0; i < nvec; ++i) xS.push_back(xs[i]->stock), xF.push_back(xs[i]->fast);
        VectorPair& out = alias == 0 ? z : alias == 1 ? *xs[0] : *xs[nvec - 1];
        N_VLinearCombination(nvec, coef, xS.data(), out.stock);
        N_VLinearCombination(nvec, coef, xF.data(), out.fast);
        ASSERT_TRUE(out.same()) << where() << ": linear combination of " << nvec << ", alias " << alias;

        for (auto& v : xs) v->fill(rng);
        std::vector<N_Vector> yS, yF, zS, zF;
        for (int i = 0; i < nvec; ++i) {
            yS.push_back(ys[i]->stock), yF.push_back(ys[i]->fast);
            // Z = Y (CVODE's Nordsieck update) or separate vectors
            VectorPair& zi = round % 2 == 0 ? *ys[i] : *xs[(i + 1) % kVec];
            zS.push_back(zi.stock), zF.push_back(zi.fast);
        }
        N_VScaleAddMulti(nvec, coef, xs[0]->stock, yS.data(), zS.data());
        N_VScaleAddMulti(nvec, coef, xs[0]->fast, yF.data(), zF.data());
        for (int i = 0; i < nvec; ++i) {
            const VectorPair& zi = round % 2 == 0 ? *ys[i] : *xs[(i + 1) % kVec];
            ASSERT_TRUE(zi.same()) << where() << ": scale-add-multi vector " << i;
        }
        N_VLinearSumVectorArray(nvec, coef[0], xS.data(), coef[1], yS.data(), yS.data());
        N_VLinearSumVectorArray(nvec, coef[0], xF.data(), coef[1], yF.data(), yF.data());
        for (int i = 0; i < nvec; ++i) ASSERT_TRUE(ys[i]->same()) << where() << ": linear-sum array";
        N_VScaleVectorArray(nvec, coef, yS.data(), xS.data());
        N_VScaleVectorArray(nvec, coef, yF.data(), xF.data());
        for (int i = 0; i < nvec; ++i) ASSERT_TRUE(xs[i]->same()) << where() << ": scale array";
    }
}

// CVODE's scalar-tolerance weights are abs, scale by rtol, add atol, check > 0, invert.
TEST_P(VectorOps, ErrorWeightsEqualCvodesScalarToleranceFormula) {
    VectorPair y(length(), c.ctx, kernels()), w(length(), c.ctx, kernels());
    for (int r = 0; r < 10; ++r) {
        y.fill(rng);
        N_VAbs(y.stock, w.stock);
        N_VScale(1e-8, w.stock, w.stock);
        N_VAddConst(w.stock, 1e-9, w.stock);
        ASSERT_GT(N_VMin(w.stock), 0.0);
        N_VInv(w.stock, w.stock);
        ASSERT_TRUE(scalarErrorWeights(y.fast, w.fast, 1e-8, 1e-9, kernels()));
        ASSERT_TRUE(w.same()) << where();
    }
    // rtol |y| + atol <= 0 must be reported (CVODE then stops with an error)
    EXPECT_FALSE(scalarErrorWeights(y.fast, w.fast, 0.0, 0.0, kernels()));
    EXPECT_FALSE(scalarErrorWeights(y.fast, w.fast, -1.0, 1e-9, kernels()));
}

INSTANTIATE_TEST_SUITE_P(Kernels, VectorOps,
                         ::testing::Combine(::testing::ValuesIn(availableKernels()),
                                            ::testing::Values(18, 7, 33)),
                         [](const ::testing::TestParamInfo<VectorOps::ParamType>& p) {
                             return std::string(vectorKernelsName(std::get<0>(p.param))) +
                                    "_n" + std::to_string(std::get<1>(p.param));
                         });

namespace {

using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;
using Vec = Eigen::VectorXd;

// The Jacobian CVODE sees: the model's analytic one with the heave columns zeroed (the RHS
// reads the prescribed heave, simulation.cpp).
Mat modelJacobian(const ModelConstants& c, const StateArray& x) {
    Mat j(kStateSize, kStateSize);
    calcJacobian(c, x.data(), j.data());
    j.col(kX1HeavePos).setZero();
    j.col(kX2HeaveVel).setZero();
    return j;
}

class Solver {
public:
    Solver(SUNContext ctx, int n, const long* generation)
        : n_(n), a_(SUNDenseMatrix(n, n, ctx)), ls_(makeNewtonLinearSolver(static_cast<std::size_t>(n), ctx, generation)),
          x_(N_VNew_Serial(n, ctx)), b_(N_VNew_Serial(n, ctx)) {}
    ~Solver() {
        SUNLinSolFree(ls_);
        SUNMatDestroy(a_);
        N_VDestroy(x_);
        N_VDestroy(b_);
    }
    Solver(const Solver&) = delete;
    Solver& operator=(const Solver&) = delete;
    int setup(const Mat& m) {
        std::copy(m.data(), m.data() + m.size(), SM_DATA_D(a_));
        return SUNLinSolSetup(ls_, a_);
    }
    Vec solve(const Vec& b) {
        std::copy(b.data(), b.data() + n_, NV_DATA_S(b_));
        EXPECT_EQ(SUNLinSolSolve(ls_, a_, x_, b_, 0.0), 0);
        return Eigen::Map<const Vec>(NV_DATA_S(x_), n_);
    }

private:
    int n_;
    SUNMatrix a_;
    SUNLinearSolver ls_;
    N_Vector x_, b_;
};

// |x - x_ref|_inf / |x_ref|_inf against Eigen's full-pivoting LU of the same matrix
double solveError(Solver& s, const Mat& m, std::mt19937_64& rng) {
    std::normal_distribution<double> nd;
    Vec b(m.rows());
    for (Eigen::Index i = 0; i < b.size(); ++i) b[i] = nd(rng);
    const Vec ref = m.fullPivLu().solve(b);
    const Vec x = s.solve(b);
    return (x - ref).lpNorm<Eigen::Infinity>() / ref.lpNorm<Eigen::Infinity>();
}

}  // namespace

TEST(NewtonSolver, SolvesTheModelsNewtonMatricesLikeAFullPivotingLu) {
    Context c;
    std::mt19937_64 rng(7);
    long generation = 0;
    Solver s(c.ctx, kStateSize, &generation);
    for (const char* id : {"A1", "A3", "I1", "P0", "L1"}) {
        const ModelConstants mc = buildModelConstants(presetById(id).params);
        const StateArray x = equilibriumState(mc, 0.0, 0.0);
        const Mat j = modelJacobian(mc, x);
        ++generation;  // a new Jacobian, then CVLS's reuses of it with other gammas
        for (double gamma : {1e-5, 1e-3, 6e-3, 5e-2}) {
            const Mat m = Mat::Identity(kStateSize, kStateSize) - gamma * j;
            ASSERT_EQ(s.setup(m), 0) << id;
            for (int r = 0; r < 3; ++r)
                EXPECT_LT(solveError(s, m, rng), 1e-11) << id << ", gamma " << gamma;
        }
    }
}

// A live edit that switches the active compensation off freezes x3..x6 (their rows become
// identity rows); a coupling added to a position row makes it a kept row.
TEST(NewtonSolver, FollowsAPatternChangeAtANewJacobian) {
    Context c;
    std::mt19937_64 rng(8);
    long generation = 1;
    Solver s(c.ctx, kStateSize, &generation);
    auto newtonMatrix = [](const char* id) {
        const ModelConstants mc = buildModelConstants(presetById(id).params);
        return Mat(Mat::Identity(kStateSize, kStateSize) - 2e-3 * modelJacobian(mc, equilibriumState(mc, 0.0, 0.0)));
    };
    const Mat active = newtonMatrix("A3"), passive = newtonMatrix("P0");
    ASSERT_NE((active.array() != 0.0).count(), (passive.array() != 0.0).count());
    Mat coupled = active;
    coupled(kX7CompPos, kX11UpperPos) = 0.25;
    const Mat& withCoupling = coupled;
    for (const Mat* m : {&active, &passive, &withCoupling, &active}) {
        ++generation;
        ASSERT_EQ(s.setup(*m), 0);
        for (int r = 0; r < 3; ++r) EXPECT_LT(solveError(s, *m, rng), 1e-11);
    }
}

TEST(NewtonSolver, NoticesALostUnitDiagonalUnderTheSameJacobian) {
    Context c;
    std::mt19937_64 rng(9);
    long generation = 1;
    Solver s(c.ctx, kStateSize, &generation);
    const ModelConstants mc = buildModelConstants(presetById("A3").params);
    Mat m = Mat::Identity(kStateSize, kStateSize) - 2e-3 * modelJacobian(mc, equilibriumState(mc, 0.0, 0.0));
    ASSERT_EQ(m(kX7CompPos, kX7CompPos), 1.0);  // a position row, eliminated
    ASSERT_EQ(s.setup(m), 0);
    EXPECT_LT(solveError(s, m, rng), 1e-11);
    m(kX7CompPos, kX7CompPos) = 1.0 + 1e-3;  // as if gamma J_ii had crossed half an ulp of 1
    ASSERT_EQ(s.setup(m), 0);
    EXPECT_LT(solveError(s, m, rng), 1e-11);
}

TEST(NewtonSolver, SolvesMatricesWithoutTheModelsStructureAndOtherSizes) {
    Context c;
    std::mt19937_64 rng(10);
    std::normal_distribution<double> nd;
    for (int n : {static_cast<int>(kStateSize), 5}) {
        Solver s(c.ctx, n, nullptr);  // no generation: every setup checks the pattern
        for (int r = 0; r < 5; ++r) {
            Mat m(n, n);
            for (Eigen::Index k = 0; k < m.size(); ++k) m.data()[k] = nd(rng);
            m += 0.5 * Mat::Identity(n, n);
            ASSERT_EQ(s.setup(m), 0);
            EXPECT_LT(solveError(s, m, rng), 1e-9) << "n = " << n;
        }
    }
}

TEST(NewtonSolver, ReportsASingularMatrixAsRecoverable) {
    Context c;
    const ModelConstants mc = buildModelConstants(presetById("A3").params);
    Mat m = Mat::Identity(kStateSize, kStateSize) - 2e-3 * modelJacobian(mc, equilibriumState(mc, 0.0, 0.0));
    m.row(kX8CompVel).setZero();  // a kept row without any entry
    Solver s(c.ctx, kStateSize, nullptr);
    EXPECT_GT(s.setup(m), 0);  // > 0: CVODE retries with a fresh Jacobian or a smaller step
}
