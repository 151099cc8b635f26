// CVODE wrapper; see cvode_integrator.h. Follows the SUNDIALS examples: check every return flag,
// route solver messages to our own handler instead of stderr.
#include "cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace heavelab {
namespace {

// Direct linear solvers for CVODE's Newton matrix M = I - gamma J. Debian's generic
// GETRF/GETRS took ~55 ms of a 250 ms A3 run, a fixed-size dense LU ~22 ms of an 85 ms one.
class LuBase {
public:
    virtual ~LuBase() = default;
    virtual int setup(const double* colMajor) = 0;
    virtual void solve(double* bx) const = 0;  // in place: b in, x out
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
        auto m = [a](int i, int j) { return a[j * N + i]; };
        // classify rows: identity (only the unit diagonal), position (unit diagonal and one
        // coupling entry in a column that is not itself a position row), the rest kept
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
                pCol_[nP_] = coupling[i];
                pVal_[nP_++] = m(i, coupling[i]);
            } else {
                kind_[i] = kKept;
                kPos_[i] = nK_;
                kRows_[nK_++] = i;
            }
        }
        for (int q = 0; q < nP_; ++q) pColKept_[q] = kind_[pCol_[q]] == kKept;
        // S = M_KK with the position columns substituted; the couplings to the eliminated
        // unknowns go to the right-hand side (rhs_)
        const int n = nK_;
        for (int c = 0; c < n; ++c)
            for (int r = 0; r < n; ++r) lu_[c * N + r] = m(kRows_[r], kRows_[c]);
        nR_ = 0;
        for (int r = 0; r < n; ++r) {
            const int k = kRows_[r];
            for (int j = 0; j < N; ++j) {
                if (kind_[j] == kKept) continue;
                const double mkj = m(k, j);
                if (mkj == 0.0) continue;
                rhsRow_[nR_] = r;
                rhsCol_[nR_] = j;
                rhsVal_[nR_++] = mkj;
            }
        }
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

    void solve(double* b) const override {
        double x[N];
        std::copy(b, b + N, x);
        // identity rows: x_i = b_i; position rows coupled to an identity row: known now
        for (int q = 0; q < nP_; ++q)
            if (!pColKept_[q]) x[pRow_[q]] = b[pRow_[q]] - pVal_[q] * b[pCol_[q]];
        // reduced right-hand side: b_K - M_K,I x_I - M_K,P (the known part of x_P)
        double v[N];
        const int n = nK_;
        for (int r = 0; r < n; ++r) v[r] = b[kRows_[r]];
        for (int e = 0; e < nR_; ++e) v[rhsRow_[e]] -= rhsVal_[e] * x[rhsCol_[e]];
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
        std::copy(x, x + N, b);
    }

private:
    enum Kind : unsigned char { kIdentity, kPosition, kKept };
    double& at(int i, int j) { return lu_[j * N + i]; }
    Kind kind_[N];
    int nP_ = 0, nK_ = 0, nR_ = 0;
    int kRows_[N], kPos_[N];
    int pRow_[N], pCol_[N];
    bool pColKept_[N];
    double pVal_[N];
    int rhsRow_[N * N], rhsCol_[N * N];
    double rhsVal_[N * N];
    double lu_[N * N];  // LU of S, leading dimension N
    int piv_[N];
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
    void solve(double* b) const override {
        Eigen::Map<Eigen::VectorXd> v(b, n_);
        v = lu_.solve(Eigen::VectorXd(v));
    }

private:
    int n_;
    Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
};

LuBase* content(SUNLinearSolver s) { return static_cast<LuBase*>(s->content); }

SUNLinearSolver makeLuLinearSolver(std::size_t n, SUNContext ctx) {
    SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
    if (s == nullptr) return nullptr;
    s->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
    s->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
    s->ops->initialize = [](SUNLinearSolver) { return 0; };
    s->ops->setup = [](SUNLinearSolver ls, SUNMatrix a) { return content(ls)->setup(SM_DATA_D(a)); };
    s->ops->solve = [](SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
        std::copy(NV_DATA_S(b), NV_DATA_S(b) + NV_LENGTH_S(b), NV_DATA_S(x));
        content(ls)->solve(NV_DATA_S(x));
        return 0;
    };
    s->ops->free = [](SUNLinearSolver ls) {
        if (ls == nullptr) return 0;
        delete content(ls);
        ls->content = nullptr;
        SUNLinSolFreeEmpty(ls);
        return 0;
    };
    if (n == 18) s->content = new ReducedLu<18>();
    else s->content = new DynamicLu(static_cast<int>(n));
    return s;
}

// CVLS forms M = I - gamma J by copying the saved Jacobian and scaling it in place; the two
// dense-matrix operations, done as plain loops. CVLS clones the matrix for the saved Jacobian
// (its copy is the one used at every reuse), so the clone gets the same operations.
void installMatrixOps(SUNMatrix m) {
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
        if (b != nullptr) installMatrixOps(b);
        return b;
    };
}

// Tight replacements for the serial N_Vector operations CVODE uses most per step. Debian's
// generic library spends ~45 % of a run in them for our 18-entry vector (special-case
// dispatch, out-of-line helpers); these are the same element-wise formulas in one loop each.
namespace nv {
inline double* at(N_Vector v) { return NV_DATA_S(v); }
inline sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
void linearSum(sunrealtype a, N_Vector x, sunrealtype b, N_Vector y, N_Vector z) {
    const double* xp = at(x);
    const double* yp = at(y);
    double* zp = at(z);
    const sunindextype n = len(x);
    if (n == 18) {  // HeaveLab's state: a constant trip count the compiler unrolls
        // CVODE's predictor is 15 calls of z = x + y per step: 1.0 * v == v exactly, so the
        // special cases give the same numbers with fewer operations
        if (a == 1.0 && b == 1.0) {
            for (int i = 0; i < 18; ++i) zp[i] = xp[i] + yp[i];
        } else if (b == 1.0) {
            for (int i = 0; i < 18; ++i) zp[i] = a * xp[i] + yp[i];
        } else {
            for (int i = 0; i < 18; ++i) zp[i] = a * xp[i] + b * yp[i];
        }
        return;
    }
    for (sunindextype i = 0; i < n; ++i) zp[i] = a * xp[i] + b * yp[i];
}
void scale(sunrealtype c, N_Vector x, N_Vector z) {
    const double* xp = at(x);
    double* zp = at(z);
    for (sunindextype i = 0, n = len(x); i < n; ++i) zp[i] = c * xp[i];
}
void constant(sunrealtype c, N_Vector z) {
    double* zp = at(z);
    for (sunindextype i = 0, n = len(z); i < n; ++i) zp[i] = c;
}
void inv(N_Vector x, N_Vector z) {
    const double* xp = at(x);
    double* zp = at(z);
    for (sunindextype i = 0, n = len(x); i < n; ++i) zp[i] = 1.0 / xp[i];
}
void addConst(N_Vector x, sunrealtype b, N_Vector z) {
    const double* xp = at(x);
    double* zp = at(z);
    for (sunindextype i = 0, n = len(x); i < n; ++i) zp[i] = xp[i] + b;
}
void absolute(N_Vector x, N_Vector z) {
    const double* xp = at(x);
    double* zp = at(z);
    for (sunindextype i = 0, n = len(x); i < n; ++i) zp[i] = std::abs(xp[i]);
}
sunrealtype wsqrSum(N_Vector x, N_Vector w) {
    const double* xp = at(x);
    const double* wp = at(w);
    double s = 0.0;
    for (sunindextype i = 0, n = len(x); i < n; ++i) s += (xp[i] * wp[i]) * (xp[i] * wp[i]);
    return s;
}
sunrealtype wrmsNorm(N_Vector x, N_Vector w) {
    return std::sqrt(wsqrSum(x, w) / static_cast<double>(len(x)));
}
// The fused operations, exactly as SUNDIALS' generic fallbacks compute them (one vector after
// the other, z = c x + 1.0 y each time), minus a dispatch per vector: CVODE uses them in the
// corrector, at every step's end (Nordsieck update) and for every output (interpolation).
int linearCombination(int nvec, sunrealtype* c, N_Vector* xs, N_Vector z) {
    scale(c[0], xs[0], z);
    for (int i = 1; i < nvec; ++i) linearSum(c[i], xs[i], 1.0, z, z);
    return 0;
}
int scaleAddMulti(int nvec, sunrealtype* a, N_Vector x, N_Vector* ys, N_Vector* zs) {
    for (int i = 0; i < nvec; ++i) linearSum(a[i], x, 1.0, ys[i], zs[i]);
    return 0;
}
int linearSumVectorArray(int nvec, sunrealtype a, N_Vector* xs, sunrealtype b, N_Vector* ys,
                         N_Vector* zs) {
    for (int i = 0; i < nvec; ++i) linearSum(a, xs[i], b, ys[i], zs[i]);
    return 0;
}
int scaleVectorArray(int nvec, sunrealtype* c, N_Vector* xs, N_Vector* zs) {
    for (int i = 0; i < nvec; ++i) scale(c[i], xs[i], zs[i]);
    return 0;
}
void install(N_Vector v) {
    v->ops->nvlinearsum = linearSum;
    v->ops->nvscale = scale;
    v->ops->nvconst = constant;
    v->ops->nvinv = inv;
    v->ops->nvaddconst = addConst;
    v->ops->nvabs = absolute;
    v->ops->nvwrmsnorm = wrmsNorm;
    v->ops->nvwsqrsumlocal = wsqrSum;
    v->ops->nvlinearcombination = linearCombination;
    v->ops->nvscaleaddmulti = scaleAddMulti;
    v->ops->nvlinearsumvectorarray = linearSumVectorArray;
    v->ops->nvscalevectorarray = scaleVectorArray;
}
}  // namespace nv


}  // namespace

struct CvodeIntegrator::Impl {
    std::size_t n;
    int numRoots;
    OdeSystem& sys;
    SUNContext ctx = nullptr;
    N_Vector y = nullptr;
    SUNMatrix mat = nullptr;
    SUNLinearSolver ls = nullptr;
    void* mem = nullptr;
    std::string lastMessage;
    bool initialized = false;
    bool stopTimeSet = false;  // a CVodeSetStopTime is in force (it survives CVodeReInit)
    double rtol = 1e-8, atol = 1e-9;  // read by ewtCb
    long maxSteps = 100000;             // per advance() call, as CVODE's mxstep in CV_NORMAL
    // advance() steps CVODE in CV_ONE_STEP mode and interpolates the outputs itself. tn is the
    // end of the last step; fresh = no step since (re)init. A root found beyond the requested
    // time is held (pendingRoot) until a later call reaches it.
    double tn = 0;
    bool fresh = true;
    bool pendingRoot = false;
    double rootT = 0;
    std::vector<double> rootY;
    long baseStats[6] = {0, 0, 0, 0, 0, 0};  // accumulated across re-inits

    Impl(std::size_t size, int roots, OdeSystem& s) : n(size), numRoots(roots), sys(s) {}

    void check(int flag, const char* fn) const {
        if (flag < 0) {
            // CVodeGetReturnFlagName returns a malloc'ed string the caller must free
            char* name = CVodeGetReturnFlagName(flag);
            std::string msg = std::string(fn) + " failed: " + (name != nullptr ? name : "?");
            std::free(name);
            if (!lastMessage.empty()) msg += " (" + lastMessage + ")";
            throw std::runtime_error(msg);
        }
    }

    static int rhsCb(sunrealtype t, N_Vector y, N_Vector yd, void* user) {
        auto* self = static_cast<Impl*>(user);
        return self->sys.rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(yd));
    }
    static int jacCb(sunrealtype t, N_Vector y, N_Vector /*fy*/, SUNMatrix j, void* user,
                     N_Vector, N_Vector, N_Vector) {
        auto* self = static_cast<Impl*>(user);
        return self->sys.jacobian(t, N_VGetArrayPointer(y), SM_DATA_D(j));
    }
    // Error weights 1 / (rtol |y_i| + atol): CVODE's scalar-tolerance formula (abs, scale, add,
    // invert, i.e. the same arithmetic) in one pass instead of four vector operations per step.
    static int ewtCb(N_Vector y, N_Vector w, void* user) {
        const auto* self = static_cast<const Impl*>(user);
        const double* yp = N_VGetArrayPointer(y);
        double* wp = N_VGetArrayPointer(w);
        const sunindextype n = N_VGetLength(y);
        for (sunindextype i = 0; i < n; ++i) {
            const double d = self->rtol * std::abs(yp[i]) + self->atol;
            if (!(d > 0.0)) return -1;
            wp[i] = 1.0 / d;
        }
        return 0;
    }
    static int rootCb(sunrealtype t, N_Vector y, sunrealtype* g, void* user) {
        auto* self = static_cast<Impl*>(user);
        return self->sys.witnesses(t, N_VGetArrayPointer(y), g);
    }
    static void errCb(int /*code*/, const char* /*module*/, const char* function, char* msg,
                      void* user) {
        auto* self = static_cast<Impl*>(user);
        self->lastMessage = std::string(function) + ": " + msg;
    }

    void rawStats(long out[6]) const {
        out[0] = out[1] = out[2] = out[3] = out[4] = out[5] = 0;
        if (mem == nullptr) return;
        CVodeGetNumSteps(mem, &out[0]);
        CVodeGetNumRhsEvals(mem, &out[1]);
        CVodeGetNumJacEvals(mem, &out[2]);
        CVodeGetNumLinSolvSetups(mem, &out[3]);
        CVodeGetNumErrTestFails(mem, &out[4]);
        CVodeGetNumNonlinSolvConvFails(mem, &out[5]);
    }
};

CvodeIntegrator::CvodeIntegrator(std::size_t size, int numRoots, OdeSystem& system)
    : impl_(std::make_unique<Impl>(size, numRoots, system)) {
    auto& m = *impl_;
    if (SUNContext_Create(nullptr, &m.ctx) != 0) throw std::runtime_error("SUNContext_Create failed");
    const auto n = static_cast<sunindextype>(size);
    m.y = N_VNew_Serial(n, m.ctx);
    if (m.y != nullptr) nv::install(m.y);  // clones made by CVODE inherit the ops
    m.mat = SUNDenseMatrix(n, n, m.ctx);
    if (m.mat != nullptr) installMatrixOps(m.mat);
    m.ls = makeLuLinearSolver(size, m.ctx);
    m.mem = CVodeCreate(CV_BDF, m.ctx);
    if (m.y == nullptr || m.mat == nullptr || m.ls == nullptr || m.mem == nullptr)
        throw std::runtime_error("CVODE allocation failed");
    m.check(CVodeSetErrHandlerFn(m.mem, &Impl::errCb, &m), "CVodeSetErrHandlerFn");
}

CvodeIntegrator::~CvodeIntegrator() {
    auto& m = *impl_;
    if (m.mem != nullptr) CVodeFree(&m.mem);
    if (m.ls != nullptr) SUNLinSolFree(m.ls);
    if (m.mat != nullptr) SUNMatDestroy(m.mat);
    if (m.y != nullptr) N_VDestroy(m.y);
    if (m.ctx != nullptr) SUNContext_Free(&m.ctx);
}

void CvodeIntegrator::init(double t0, const double* x0, const IntegratorSettings& s) {
    auto& m = *impl_;
    std::copy(x0, x0 + m.n, N_VGetArrayPointer(m.y));
    if (!m.initialized) {
        m.check(CVodeInit(m.mem, &Impl::rhsCb, t0, m.y), "CVodeInit");
        m.check(CVodeSetUserData(m.mem, &m), "CVodeSetUserData");
        m.check(CVodeSetLinearSolver(m.mem, m.ls, m.mat), "CVodeSetLinearSolver");
        m.check(CVodeSetJacFn(m.mem, &Impl::jacCb), "CVodeSetJacFn");
        if (m.numRoots > 0) {
            m.check(CVodeRootInit(m.mem, m.numRoots, &Impl::rootCb), "CVodeRootInit");
            // a witness that sits at zero right after a re-init is expected, not an error
            m.check(CVodeSetNoInactiveRootWarn(m.mem), "CVodeSetNoInactiveRootWarn");
        }
        m.initialized = true;
    } else {
        m.check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
    }
    if (!(s.rtol >= 0.0) || !(s.atol >= 0.0) || (s.rtol == 0.0 && s.atol == 0.0))
        throw std::runtime_error("CVodeWFtolerances: rtol and atol must be >= 0, not both 0");
    m.rtol = s.rtol;
    m.atol = s.atol;
    m.check(CVodeWFtolerances(m.mem, &Impl::ewtCb), "CVodeWFtolerances");
    m.check(CVodeSetMaxStep(m.mem, s.maxStep), "CVodeSetMaxStep");
    m.check(CVodeSetMaxNumSteps(m.mem, s.maxNumSteps), "CVodeSetMaxNumSteps");
    m.maxSteps = s.maxNumSteps;
    m.tn = t0;
    m.fresh = true;
    m.pendingRoot = false;
    std::fill(std::begin(m.baseStats), std::end(m.baseStats), 0L);
}

void CvodeIntegrator::reinit(double t0, const double* x0) {
    auto& m = *impl_;
    long cur[6];
    m.rawStats(cur);
    for (int i = 0; i < 6; ++i) m.baseStats[i] += cur[i];
    std::copy(x0, x0 + m.n, N_VGetArrayPointer(m.y));
    m.check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
    m.tn = t0;
    m.fresh = true;
    m.pendingRoot = false;
}

// CV_NORMAL would do the same steps (its step sizes never depend on tout, only the first step
// after a (re)init does, through the tout it is given, which is passed on here unchanged) and
// return CVodeGetDky(tout); but it also interpolates once more per output for the root check
// of [t_prev_out, tout] and pays a full CVode call per output. Stepping in CV_ONE_STEP mode and
// interpolating here gives the same outputs (root times can differ within the root tolerance,
// since the root search brackets the whole step) at about 10 % less cost.
StepResult CvodeIntegrator::advance(double tout, double& tReached, double* x) {
    auto& m = *impl_;
    if (m.stopTimeSet) {
        // SUNDIALS 6.4 has no CVodeClearStopTime and CVodeReInit keeps the old stop time; one
        // far beyond any run never shortens a step, so this is the run without a stop time
        m.check(CVodeSetStopTime(m.mem, 1e300), "CVodeSetStopTime");
        m.stopTimeSet = false;
    }
    m.lastMessage.clear();
    double* y = N_VGetArrayPointer(m.y);
    if (m.pendingRoot && tout >= m.rootT) {
        m.pendingRoot = false;
        std::copy(m.rootY.begin(), m.rootY.end(), x);
        tReached = m.rootT;
        return StepResult::kRoot;
    }
    if (m.fresh && tout == m.tn) {  // nothing to integrate: the (re)initial state
        std::copy(y, y + m.n, x);
        tReached = tout;
        return StepResult::kReachedTime;
    }
    long steps = 0;
    while (m.tn < tout && !m.pendingRoot) {
        if (steps >= m.maxSteps) {
            m.lastMessage = "CVode: at t = " + std::to_string(m.tn) + ", mxstep steps taken before reaching tout";
            m.check(CV_TOO_MUCH_WORK, "CVode");
        }
        sunrealtype tret = 0;
        const int flag = CVode(m.mem, tout, m.y, &tret, CV_ONE_STEP);
        m.check(flag, "CVode");
        ++steps;
        m.fresh = false;
        if (flag == CV_ROOT_RETURN) {
            if (tret <= tout) {  // the root comes first
                std::copy(y, y + m.n, x);
                tReached = tret;
                m.tn = tret;  // the caller re-initialises here
                return StepResult::kRoot;
            }
            // outputs before the root first; the step's polynomial still covers them
            m.pendingRoot = true;
            m.rootT = tret;
            m.rootY.assign(y, y + m.n);
        } else if (flag == CV_TSTOP_RETURN && tret < tout) {  // as CV_NORMAL: stop there
            m.tn = tret;
            std::copy(y, y + m.n, x);
            tReached = tret;
            return StepResult::kReachedTime;
        } else {
            m.tn = tret;  // end of the step (or the stop time)
        }
        CVodeGetCurrentTime(m.mem, &tret);
        m.tn = std::max(m.tn, tret);
    }
    m.check(CVodeGetDky(m.mem, tout, 0, m.y), "CVodeGetDky");
    std::copy(y, y + m.n, x);
    tReached = tout;
    return StepResult::kReachedTime;
}

StepResult CvodeIntegrator::advance(double tout, double& tReached, double* x, double tstop) {
    auto& m = *impl_;
    m.check(CVodeSetStopTime(m.mem, tstop), "CVodeSetStopTime");
    m.stopTimeSet = false;  // not cleared by the call below
    const StepResult r = advance(tout, tReached, x);
    m.stopTimeSet = true;
    return r;
}

void CvodeIntegrator::rootInfo(int* directions) const {
    impl_->check(CVodeGetRootInfo(impl_->mem, directions), "CVodeGetRootInfo");
}

IntegratorStats CvodeIntegrator::stats() const {
    long cur[6];
    impl_->rawStats(cur);
    const long* b = impl_->baseStats;
    return {b[0] + cur[0], b[1] + cur[1], b[2] + cur[2], b[3] + cur[3], b[4] + cur[4], b[5] + cur[5]};
}

double CvodeIntegrator::currentTime() const {
    sunrealtype t = 0;
    CVodeGetCurrentTime(impl_->mem, &t);
    return t;
}

}  // namespace heavelab
