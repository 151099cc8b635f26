// RAII wrapper around SUNDIALS CVODE (6.x): BDF, Newton iteration, direct linear solver (our
// own SUNLinearSolver: position rows eliminated, LU with partial pivoting on the rest) with a
// user Jacobian, and root finding. CVODE steps in CV_ONE_STEP mode and outputs are interpolated
// here (what CV_NORMAL returns); the hot serial N_Vector and dense-matrix operations are plain
// loops (speed only). The model's settings: rtol 1e-8, atol 1e-9, max step 0.05 s, mxstep
// >= 1e5 per output interval. Owns the SUNContext, so one instance per thread.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

namespace heavelab {

// The ODE seen by the integrator. Callbacks must not throw (they are called from C frames):
// return 0 for success, > 0 for a recoverable failure, < 0 for an unrecoverable one.
class OdeSystem {
public:
    virtual ~OdeSystem() = default;
    virtual int rhs(double t, const double* x, double* xdot) = 0;
    virtual int jacobian(double t, const double* x, double* jacColMajor) = 0;
    virtual int witnesses(double t, const double* x, double* g) = 0;
};

struct IntegratorSettings {
    double rtol = 1e-8;
    double atol = 1e-9;
    double maxStep = 0.05;
    long maxNumSteps = 100000;
};

struct IntegratorStats {
    long steps = 0, rhsEvals = 0, jacEvals = 0, linSetups = 0, errTestFails = 0, nonlinConvFails = 0;
};

enum class StepResult { kReachedTime, kRoot };

class CvodeIntegrator {
public:
    CvodeIntegrator(std::size_t size, int numRoots, OdeSystem& system);
    ~CvodeIntegrator();
    CvodeIntegrator(const CvodeIntegrator&) = delete;
    CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

    // Start a fresh run (statistics restart from zero); may be called again for a new run.
    void init(double t0, const double* x0, const IntegratorSettings& settings);
    // Restart the step history at (t0, x0) within a run (roots, parameter edits).
    void reinit(double t0, const double* x0);
    // Integrate towards tout (CV_NORMAL); writes the state at the returned time into x.
    // Returns kRoot if a root was found first (tReached is then the root time).
    // Throws std::runtime_error naming the CVODE flag and the last message on failure.
    StepResult advance(double tout, double& tReached, double* x);
    // The same, but CVODE may not step past tstop (CVodeSetStopTime; timed events): the state
    // up to tstop is exactly that of a run without it except in the one step that would cross
    // tstop, which is shortened to end on it. tstop must not be behind the current time. The
    // next advance without a stop time clears it, also after this one threw.
    StepResult advance(double tout, double& tReached, double* x, double tstop);
    // Root directions of the last kRoot return (+1 rising, -1 falling, 0 none), numRoots entries.
    void rootInfo(int* directions) const;
    IntegratorStats stats() const;
    double currentTime() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace heavelab
