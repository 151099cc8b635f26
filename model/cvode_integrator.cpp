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
#include <cstring>
#include <stdexcept>
#include <string>

namespace heavelab {
namespace {

// Direct linear solver for CVODE's Newton matrix M = I - gamma J, factorised with Eigen's
// partial-pivoting LU. Same algorithm as SUNLinSol_Dense, but a fixed-size 18x18 kernel that the
// compiler vectorises: Debian's generic SUNDIALS GETRS/GETRF took ~22 % of a run, this ~5 %.
class EigenLuBase {
public:
    virtual ~EigenLuBase() = default;
    virtual int setup(const double* colMajor) = 0;
    virtual void solve(const double* b, double* x) const = 0;
};

template <int N>
class EigenLu final : public EigenLuBase {
public:
    explicit EigenLu(int n) : n_(n) {}
    int setup(const double* a) override {
        using Mat = Eigen::Matrix<double, N, N>;
        lu_.compute(Eigen::Map<const Mat>(a, n_, n_));
        // a singular Newton matrix is recoverable: CVODE retries with a smaller step
        const double d = lu_.matrixLU().diagonal().cwiseAbs().minCoeff();
        return d > 0.0 && std::isfinite(d) ? 0 : 1;
    }
    void solve(const double* b, double* x) const override {
        using Vec = Eigen::Matrix<double, N, 1>;
        Eigen::Map<Vec>(x, n_) = lu_.solve(Eigen::Map<const Vec>(b, n_));
    }

private:
    int n_;
    Eigen::PartialPivLU<Eigen::Matrix<double, N, N>> lu_;
};

EigenLuBase* content(SUNLinearSolver s) { return static_cast<EigenLuBase*>(s->content); }

SUNLinearSolver makeEigenLinearSolver(std::size_t n, SUNContext ctx) {
    SUNLinearSolver s = SUNLinSolNewEmpty(ctx);
    if (s == nullptr) return nullptr;
    s->ops->gettype = [](SUNLinearSolver) { return SUNLINEARSOLVER_DIRECT; };
    s->ops->getid = [](SUNLinearSolver) { return SUNLINEARSOLVER_CUSTOM; };
    s->ops->initialize = [](SUNLinearSolver) { return 0; };
    s->ops->setup = [](SUNLinearSolver ls, SUNMatrix a) { return content(ls)->setup(SM_DATA_D(a)); };
    s->ops->solve = [](SUNLinearSolver ls, SUNMatrix, N_Vector x, N_Vector b, sunrealtype) {
        content(ls)->solve(N_VGetArrayPointer(b), N_VGetArrayPointer(x));
        return 0;
    };
    s->ops->free = [](SUNLinearSolver ls) {
        if (ls == nullptr) return 0;
        delete content(ls);
        ls->content = nullptr;
        SUNLinSolFreeEmpty(ls);
        return 0;
    };
    const int ni = static_cast<int>(n);
    if (n == 18) s->content = new EigenLu<18>(ni);
    else s->content = new EigenLu<Eigen::Dynamic>(ni);
    return s;
}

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
    long baseStats[6] = {0, 0, 0, 0, 0, 0};  // accumulated across re-inits

    Impl(std::size_t size, int roots, OdeSystem& s) : n(size), numRoots(roots), sys(s) {}

    void check(int flag, const char* fn) const {
        if (flag < 0) {
            std::string msg = std::string(fn) + " failed: " + CVodeGetReturnFlagName(flag);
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
    m.mat = SUNDenseMatrix(n, n, m.ctx);
    m.ls = makeEigenLinearSolver(size, m.ctx);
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
    m.check(CVodeSStolerances(m.mem, s.rtol, s.atol), "CVodeSStolerances");
    m.check(CVodeSetMaxStep(m.mem, s.maxStep), "CVodeSetMaxStep");
    m.check(CVodeSetMaxNumSteps(m.mem, s.maxNumSteps), "CVodeSetMaxNumSteps");
    std::fill(std::begin(m.baseStats), std::end(m.baseStats), 0L);
}

void CvodeIntegrator::reinit(double t0, const double* x0) {
    auto& m = *impl_;
    long cur[6];
    m.rawStats(cur);
    for (int i = 0; i < 6; ++i) m.baseStats[i] += cur[i];
    std::copy(x0, x0 + m.n, N_VGetArrayPointer(m.y));
    m.check(CVodeReInit(m.mem, t0, m.y), "CVodeReInit");
}

StepResult CvodeIntegrator::advance(double tout, double& tReached, double* x) {
    auto& m = *impl_;
    m.lastMessage.clear();
    sunrealtype tret = 0;
    const int flag = CVode(m.mem, tout, m.y, &tret, CV_NORMAL);
    m.check(flag, "CVode");
    tReached = tret;
    const double* y = N_VGetArrayPointer(m.y);
    std::copy(y, y + m.n, x);
    return flag == CV_ROOT_RETURN ? StepResult::kRoot : StepResult::kReachedTime;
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
