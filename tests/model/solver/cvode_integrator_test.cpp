// CvodeIntegrator against an exact solution: the harmonic oscillator y1' = y2, y2' = -y1 from
// (1, 0), i.e. y = (cos t, -sin t). The stop time of an advance that throws must not stay
// armed in CVODE: a later advance without a stop time reaches its target, in the same run or in
// a new one (CVodeReInit keeps the stop time).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "model/solver/cvode_integrator.h"

using namespace heavelab;

namespace {

// Fails (unrecoverably, as a non-finite model would) once asked for t > failAfter.
struct Oscillator : OdeSystem {
    double failAfter = std::numeric_limits<double>::infinity();
    int rhs(double t, const double* y, double* yd) override {
        if (t > failAfter) return -1;
        yd[0] = y[1];
        yd[1] = -y[0];
        return 0;
    }
    int jacobian(double /*t*/, const double* /*y*/, double* jac) override {
        jac[0] = 0.0;   // d f1 / d y1  (column-major)
        jac[1] = -1.0;  // d f2 / d y1
        jac[2] = 1.0;   // d f1 / d y2
        jac[3] = 0.0;   // d f2 / d y2
        return 0;
    }
    int witnesses(double /*t*/, const double* /*y*/, double* /*g*/) override { return 0; }
};

IntegratorSettings tight() {
    IntegratorSettings s;
    s.rtol = 1e-10;
    s.atol = 1e-12;
    s.maxStep = 0.05;
    return s;
}

}  // namespace

TEST(CvodeIntegrator, ReachesItsTargetOnTheExactSolution) {
    Oscillator sys;
    CvodeIntegrator integ(2, 0, sys);
    const double y0[2] = {1.0, 0.0};
    integ.init(0.0, y0, tight());
    double x[2] = {0, 0};
    double tr = 0;
    EXPECT_EQ(integ.advance(10.0, tr, x), StepResult::kReachedTime);
    EXPECT_EQ(tr, 10.0);
    EXPECT_NEAR(x[0], std::cos(10.0), 1e-7);
    EXPECT_NEAR(x[1], -std::sin(10.0), 1e-7);
}

TEST(CvodeIntegrator, AStopTimeEndsTheAdvanceThere) {
    Oscillator sys;
    CvodeIntegrator integ(2, 0, sys);
    const double y0[2] = {1.0, 0.0};
    integ.init(0.0, y0, tight());
    double x[2] = {0, 0};
    double tr = 0;
    EXPECT_EQ(integ.advance(10.0, tr, x, 3.0), StepResult::kReachedTime);
    EXPECT_EQ(tr, 3.0);
    EXPECT_NEAR(x[0], std::cos(3.0), 1e-8);
}

TEST(CvodeIntegrator, AThrowMidAdvanceLeavesNoStopTimeArmedForANewRun) {
    Oscillator sys;
    CvodeIntegrator integ(2, 0, sys);
    const double y0[2] = {1.0, 0.0};
    integ.init(0.0, y0, tight());
    double x[2] = {0, 0};
    double tr = 0;
    sys.failAfter = 2.0;  // between the start and the stop time 3 s
    EXPECT_THROW(integ.advance(4.0, tr, x, 3.0), std::runtime_error);

    sys.failAfter = std::numeric_limits<double>::infinity();
    integ.init(0.0, y0, tight());  // a new run, as Simulation::reset makes after a failure
    EXPECT_EQ(integ.advance(10.0, tr, x), StepResult::kReachedTime);
    EXPECT_EQ(tr, 10.0) << "stopped at the stop time of the advance that threw";
    EXPECT_NEAR(x[0], std::cos(10.0), 1e-7);
    EXPECT_NEAR(x[1], -std::sin(10.0), 1e-7);
}

TEST(CvodeIntegrator, AThrowMidAdvanceLeavesNoStopTimeArmedAfterAReinit) {
    Oscillator sys;
    CvodeIntegrator integ(2, 0, sys);
    const double y0[2] = {1.0, 0.0};
    integ.init(0.0, y0, tight());
    double x[2] = {0, 0};
    double tr = 0;
    sys.failAfter = 2.0;
    EXPECT_THROW(integ.advance(4.0, tr, x, 3.0), std::runtime_error);

    sys.failAfter = std::numeric_limits<double>::infinity();
    const double y1[2] = {std::cos(1.0), -std::sin(1.0)};
    integ.reinit(1.0, y1);  // within the run, as a root or a live edit restarts the history
    EXPECT_EQ(integ.advance(10.0, tr, x), StepResult::kReachedTime);
    EXPECT_EQ(tr, 10.0);
    EXPECT_NEAR(x[0], std::cos(10.0), 1e-7);
    EXPECT_NEAR(x[1], -std::sin(10.0), 1e-7);
}
