// See newton_solver.h. No model equations here: LU of the Newton matrix M = I - gamma J
// (CVODE's BDF corrector), with the model's position rows eliminated first.
#include "model/solver/newton_solver.h"

#include "model/physics/state.h"

#include <nvector/nvector_serial.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace heavelab {
namespace {

class LuBase {
public:
    virtual ~LuBase() = default;
    // Counts Jacobian evaluations (owned by the integrator). Between two evaluations CVLS forms
    // M = I - gamma J from the same saved J, so M's off-diagonal pattern cannot change.
    const long* jacobianGeneration = nullptr;
    virtual int setup(const double* colMajor) = 0;
    virtual void solve(const double* b, double* x) const = 0;  // b and x do not overlap
};

// For the model's structure: most rows of M are "position" rows x_p' = x_v, i.e. row p of M is
// e_p - gamma e_v (one coupling entry m_p), or identity rows (frozen states, and the heave
// velocity whose derivative is the input). Those are eliminated first, x_p = b_p - m_p x_v,
// which leaves the Schur complement S = M_KK - M_KP diag(m) E on the remaining velocity-like
// rows K (7 of 18 for A3: the second-order form I - gamma C - gamma^2 K of the mechanics), and
// S is factorised by LU with partial pivoting. The structure is read from each M (a row that
// does not fit stays in K), so any system is solved; it only gets faster with this shape.
// Against a full 18 x 18 LU (~2 000 flops per setup, 324 per solve, a dependency chain of 18
// divisions) this is ~10x less work; the results differ by rounding only (another elimination
// order), which moves the metrics by < 1e-6 (golden tolerance 2e-4).
template <int N>
class ReducedLu final : public LuBase {
public:
    int setup(const double* a) override {
        // M's pattern (which entries are non-zero, which diagonals are exactly 1) only changes
        // with the model's constants, so the classification is redone only when it differs.
        // It is compared as masks of the entries' width (a loop without branches) whenever
        // the Jacobian is new or an eliminated row lost its unit diagonal.
        const long generation = jacobianGeneration != nullptr ? *jacobianGeneration : -1;
        if (!classified_ || generation < 0 || generation != classifiedGeneration_ ||
            !unitDiagonalsHold(a)) {
            std::uint64_t diff = classified_ ? 0 : 1;
            for (int k = 0; k < N * N; ++k) {
                const std::uint64_t nz = a[k] != 0.0 ? ~std::uint64_t{0} : 0;
                diff |= nz ^ nonZero_[k];
                nonZero_[k] = nz;
            }
            for (int i = 0; i < N; ++i) {
                const std::uint64_t one = a[i * N + i] == 1.0 ? ~std::uint64_t{0} : 0;
                diff |= one ^ unitDiagonal_[i];
                unitDiagonal_[i] = one;
            }
            if (diff != 0) classify(a);
            classified_ = true;
            classifiedGeneration_ = generation;
        }
        auto m = [a](int i, int j) { return a[j * N + i]; };
        for (int q = 0; q < nP_; ++q) pVal_[q] = m(pRow_[q], pCol_[q]);
        // S = M_KK with the position columns substituted; the couplings to the eliminated
        // unknowns go to the right-hand side (rhs_)
        const int n = nK_;
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r) lu_[c * N + r] = m(kRows_[r], kRows_[c]);
        for (int e = 0; e < nR_; ++e) rhsVal_[e] = m(kRows_[rhsRow_[e]], rhsCol_[e]);
        for (int q = 0; q < nP_; ++q) {
            if (!pColKept_[q]) continue;
            const int c = kPos_[pCol_[q]];
            for (int r = 0; r < n; ++r) {
                const double mkp = m(kRows_[r], pRow_[q]);
                if (mkp != 0.0) lu_[c * N + r] -= mkp * pVal_[q];
            }
        }
        // LU with partial pivoting of S (zero entries skipped)
        int rows[N];
        for (int k = 0; k < n; ++k) {
            int p = k;
            double best = std::abs(at(k, k));
            for (int i = k + 1; i < n; ++i)
                if (std::abs(at(i, k)) > best) best = std::abs(at(i, k)), p = i;
            piv_[k] = p;
            if (!(best > 0.0) || !std::isfinite(best)) return k + 1;  // singular: recoverable
            if (p != k)
                for (int j = 0; j < n; ++j) std::swap(at(k, j), at(p, j));
            const double inv = 1.0 / at(k, k);
            int nr = 0;
            for (int i = k + 1; i < n; ++i)
                if (at(i, k) != 0.0) at(i, k) *= inv, rows[nr++] = i;
            if (nr == 0) continue;
            const double* colk = &lu_[k * N];
            for (int j = k + 1; j < n; ++j) {
                const double akj = at(k, j);
                if (akj == 0.0) continue;
                double* col = &lu_[j * N];
                for (int r = 0; r < nr; ++r) col[rows[r]] -= colk[rows[r]] * akj;
            }
        }
        return 0;
    }

    void solve(const double* b, double* x) const override {
        switch (nK_) {  // the Schur block's size as a constant: the triangular loops unroll
#define HEAVELAB_LU_CASE(k) \
    case k: solveKept<k>(b, x); return;
            HEAVELAB_LU_CASE(1) HEAVELAB_LU_CASE(2) HEAVELAB_LU_CASE(3)
            HEAVELAB_LU_CASE(4) HEAVELAB_LU_CASE(5) HEAVELAB_LU_CASE(6) HEAVELAB_LU_CASE(7)
            HEAVELAB_LU_CASE(8) HEAVELAB_LU_CASE(9) HEAVELAB_LU_CASE(10)
#undef HEAVELAB_LU_CASE
            default: solveKept<N>(b, x, nK_); return;
        }
    }

private:
    // The eliminated rows (identity and position) need an exact unit diagonal; with the same
    // saved J it only changes if gamma J_ii crosses half an ulp of 1. Kept rows may have any.
    bool unitDiagonalsHold(const double* a) const {
        for (int i = 0; i < N; ++i)
            if (kind_[i] != kKept && a[i * N + i] != 1.0) return false;
        return true;
    }

    // Classify rows: identity (only the unit diagonal), position (unit diagonal and one
    // coupling entry in a column that is not itself a position row), the rest kept; and list
    // the kept rows' couplings to the eliminated unknowns (they go to the right-hand side).
    void classify(const double* a) {
        auto m = [a](int i, int j) { return a[j * N + i]; };
        int offCount[N], coupling[N];
        for (int i = 0; i < N; ++i) {
            offCount[i] = 0;
            coupling[i] = -1;
            for (int j = 0; j < N; ++j)
                if (j != i && m(i, j) != 0.0) ++offCount[i], coupling[i] = j;
        }
        auto candidate = [&](int i) { return m(i, i) == 1.0 && offCount[i] == 1; };
        nP_ = nK_ = 0;
        for (int i = 0; i < N; ++i) {
            if (m(i, i) == 1.0 && offCount[i] == 0) {
                kind_[i] = kIdentity;
            } else if (candidate(i) && !candidate(coupling[i])) {
                kind_[i] = kPosition;
                pRow_[nP_] = i;
                pCol_[nP_++] = coupling[i];
            } else {
                kind_[i] = kKept;
                kPos_[i] = nK_;
                kRows_[nK_++] = i;
            }
        }
        for (int q = 0; q < nP_; ++q) pColKept_[q] = kind_[pCol_[q]] == kKept;
        nR_ = 0;
        for (int r = 0; r < nK_; ++r) {
            const int k = kRows_[r];
            rhsStart_[r] = nR_;
            for (int j = 0; j < N; ++j) {
                if (kind_[j] == kKept || m(k, j) == 0.0) continue;
                rhsRow_[nR_] = r;
                rhsCol_[nR_++] = j;
            }
        }
        rhsStart_[nK_] = nR_;
    }

    // x = M^-1 b for a Schur block of K rows (K = n when n is known only at run time).
    template <int K>
    void solveKept(const double* b, double* x, int n = K) const {
        std::copy(b, b + N, x);
        // identity rows: x_i = b_i; position rows coupled to an identity row: known now
        for (int q = 0; q < nP_; ++q)
            if (!pColKept_[q]) x[pRow_[q]] = b[pRow_[q]] - pVal_[q] * b[pCol_[q]];
        // reduced right-hand side: b_K - M_K,I x_I - M_K,P (the known part of x_P)
        double v[K];
        for (int r = 0; r < n; ++r) {  // row by row, in a register (same order of operations)
            double vr = b[kRows_[r]];
            for (int e = rhsStart_[r]; e < rhsStart_[r + 1]; ++e) vr -= rhsVal_[e] * x[rhsCol_[e]];
            v[r] = vr;
        }
        for (int k = 0; k < n; ++k)
            if (piv_[k] != k) std::swap(v[k], v[piv_[k]]);
        for (int j = 0; j < n; ++j) {  // L y = P v (unit diagonal)
            const double vj = v[j];
            const double* col = &lu_[j * N];
            for (int i = j + 1; i < n; ++i) v[i] -= col[i] * vj;
        }
        for (int j = n - 1; j >= 0; --j) {  // U z = y
            const double* col = &lu_[j * N];
            v[j] /= col[j];
            const double vj = v[j];
            for (int i = 0; i < j; ++i) v[i] -= col[i] * vj;
        }
        for (int r = 0; r < n; ++r) x[kRows_[r]] = v[r];
        for (int q = 0; q < nP_; ++q)
            if (pColKept_[q]) x[pRow_[q]] = b[pRow_[q]] - pVal_[q] * x[pCol_[q]];
    }

    enum Kind : unsigned char { kIdentity, kPosition, kKept };
    double& at(int i, int j) { return lu_[j * N + i]; }
    Kind kind_[N];
    int nP_ = 0, nK_ = 0, nR_ = 0;
    int kRows_[N], kPos_[N];
    int pRow_[N], pCol_[N];
    bool pColKept_[N];
    double pVal_[N];
    int rhsRow_[N * N], rhsCol_[N * N];
    int rhsStart_[N + 1];  // row r's entries are rhsStart_[r] .. rhsStart_[r + 1] - 1
    double rhsVal_[N * N];
    double lu_[N * N];  // LU of S, leading dimension N
    int piv_[N];
    // the pattern the classification was made for: non-zero entries, exactly-1 diagonals
    std::uint64_t nonZero_[N * N] = {};  // all ones where non-zero
    std::uint64_t unitDiagonal_[N] = {};  // all ones where exactly 1
    bool classified_ = false;
    long classifiedGeneration_ = -1;  // the Jacobian generation the pattern was checked for
};

// Any other size (not used by HeaveLab, kept so the wrapper stays general): Eigen.
class DynamicLu final : public LuBase {
public:
    explicit DynamicLu(int n) : n_(n) {}
    int setup(const double* a) override {
        lu_.compute(Eigen::Map<const Eigen::MatrixXd>(a, n_, n_));
        const double d = lu_.matrixLU().diagonal().cwiseAbs().minCoeff();
        return d > 0.0 && std::isfinite(d) ? 0 : 1;
    }
    void solve(const double* b, double* x) const override {
        Eigen::Map<Eigen::VectorXd>(x, n_) = lu_.solve(Eigen::Map<const Eigen::VectorXd>(b, n_));
    }

private:
    int n_;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

LuBase* content(SUNLinearSolver s) { return static_cast<LuBase*>(s->content); }

}  // namespace

SUNLinearSolver makeNewtonLinearSolver(std::size_t n, SUNContext ctx, const long* jacobianGeneration) {
    SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
    if (s == nullptr) return nullptr;
    s->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
    s->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
    s->ops->initialize = [](SUNLinearSolver) { return 0; };
    s->ops->setup = [](SUNLinearSolver ls, SUNMatrix a) { return content(ls)->setup(SM_DATA_D(a)); };
    s->ops->solve = [](SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
        double* xp = NV_DATA_S(x);
        const double* bp = NV_DATA_S(b);
        if (xp != bp) {  // CVLS passes two vectors; the in-place case copes all the same
            content(ls)->solve(bp, xp);
        } else {
            std::vector<double> copy(bp, bp + NV_LENGTH_S(b));
            content(ls)->solve(copy.data(), xp);
        }
        return 0;
    };
    s->ops->free = [](SUNLinearSolver ls) {
        if (ls == nullptr) return 0;
        delete content(ls);
        ls->content = nullptr;
        SUNLinSolFreeEmpty(ls);
        return 0;
    };
    LuBase* lu = n == kStateSize ? static_cast<LuBase*>(new ReducedLu<kStateSize>())
                         : static_cast<LuBase*>(new DynamicLu(static_cast<int>(n)));
    lu->jacobianGeneration = jacobianGeneration;
    s->content = lu;
    return s;
}


// CVLS forms M = I - gamma J by copying the saved Jacobian and scaling it in place; the two
// dense-matrix operations, done as plain loops. CVLS clones the matrix for the saved Jacobian
// (its copy is the one used at every reuse), so the clone gets the same operations.
void installDenseMatrixOps(SUNMatrix m) {
    m->ops->copy = [](SUNMatrix a, SUNMatrix b) {
        std::copy(SM_DATA_D(a), SM_DATA_D(a) + SM_LDATA_D(a), SM_DATA_D(b));
        return 0;
    };
    m->ops->scaleaddi = [](sunrealtype c, SUNMatrix a) {
        const sunindextype rows = SM_ROWS_D(a), cols = SM_COLUMNS_D(a);
        double* d = SM_DATA_D(a);
        for (sunindextype k = 0; k < rows * cols; ++k) d[k] *= c;
        for (sunindextype j = 0; j < std::min(rows, cols); ++j) d[j * rows + j] += 1.0;
        return 0;
    };
    m->ops->zero = [](SUNMatrix a) {
        std::fill(SM_DATA_D(a), SM_DATA_D(a) + SM_LDATA_D(a), 0.0);
        return 0;
    };
    m->ops->clone = [](SUNMatrix a) {
        SUNMatrix b = SUNDenseMatrix(SM_ROWS_D(a), SM_COLUMNS_D(a), a->sunctx);
        if (b != nullptr) installDenseMatrixOps(b);
        return b;
    };
}

}  // namespace heavelab
