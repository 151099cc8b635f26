// CVODE wrapper; see cvode_integrator.h. Follows the SUNDIALS examples: check every return flag,
// route solver messages to our own handler instead of stderr.
#include "model/solver/cvode_integrator.h"

#include "model/solver/newton_solver.h"
#include "model/solver/serial_vector_ops.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace heavelab {
namespace {

// Marks a stop time as armed when it goes out of scope, however the scope is left.
class StopTimeArmed {
public:
    explicit StopTimeArmed(bool& flag) : flag_(flag) {}
    StopTimeArmed(const StopTimeArmed&) = delete;
    StopTimeArmed& operator=(const StopTimeArmed&) = delete;
    ~StopTimeArmed() { flag_ = true; }

private:
    bool& flag_;
};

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
    long jacobianGeneration = 0;  // Jacobian evaluations so far (read by the linear solver)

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
        ++self->jacobianGeneration;
        return self->sys.jacobian(t, N_VGetArrayPointer(y), SM_DATA_D(j));
    }
    // Error weights 1 / (rtol |y_i| + atol): CVODE's scalar-tolerance formula (abs, scale, add,
    // invert, i.e. the same arithmetic) in one pass instead of four vector operations per step.
    static int ewtCb(N_Vector y, N_Vector w, void* user) {
        const auto* self = static_cast<const Impl*>(user);
        return scalarErrorWeights(y, w, self->rtol, self->atol) ? 0 : -1;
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
    if (m.y != nullptr) installFastVectorOps(m.y);  // clones made by CVODE inherit the ops
    m.mat = SUNDenseMatrix(n, n, m.ctx);
    if (m.mat != nullptr) installDenseMatrixOps(m.mat);
    m.ls = makeNewtonLinearSolver(size, m.ctx, &m.jacobianGeneration);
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
    m.stopTimeSet = false;  // so the call below does not clear it
    // from here CVODE has tstop armed, also when the call below throws: the next advance
    // without a stop time must clear it
    const StopTimeArmed armed(m.stopTimeSet);
    return advance(tout, tReached, x);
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
