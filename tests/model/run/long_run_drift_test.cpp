// Long runs must not drift: A1 at the model's tolerances (rtol 1e-8, atol 1e-9) over 24 000 s
// keeps its mean bit load at the tight-tolerance value, and its state repeats wave after wave.
// An integrated vessel heave would walk off (x2 error ~1.6e-8 m/s) and take the mean from 59.99
// to 59.90 kN; the heave is prescribed, not integrated.
#include <gtest/gtest.h>

#include <cmath>

#include "model/physics/heave.h"
#include "model/io/scenario.h"
#include "model/run/simulation.h"

using namespace heavelab;

namespace {

// Mean bit load over sample windows, and the state at chosen times.
class LongRunSink : public SampleSink {
  public:
    explicit LongRunSink(double dt) : dt_(dt) {}
    void onSample(const Sample& s) override {
        const long k = std::lround(s.t / dt_);
        if (k >= idx(100) && k < idx(6000)) early_.add(s.s.bitLoad);
        if (k >= idx(18000) && k < idx(24000)) late_.add(s.s.bitLoad);
        if (k >= idx(100) && k < idx(24000)) all_.add(s.s.bitLoad);
        if (k == idx(6000)) at6000 = s;
        if (k == idx(24000)) at24000 = s;
    }
    struct Mean {
        double sum = 0;
        long n = 0;
        void add(double v) { sum += v, ++n; }
        double kN() const { return sum / static_cast<double>(n) * 1e-3; }
    };
    Mean early_, late_, all_;
    Sample at6000, at24000;

  private:
    long idx(double t) const { return std::lround(t / dt_); }
    double dt_;
};

}  // namespace

TEST(LongRun, A1MeanBitLoadHoldsOver24000s) {
    Params p = presetById("A1").params;  // default tolerances of the spec
    p.set(P::t_end, 24000.0);
    LongRunSink sink(p[P::dt_out]);
    Simulation sim(p);
    sim.advanceTo(p[P::t_end], sink);

    // Tight-tolerance truth (rtol 1e-10, atol 1e-11, measured with the pre-fix integration,
    // which drifts 100x less there): 59.9924 kN over [100, 6000) s, 59.9941 kN over
    // [100, 24000) s. The bound is 0.02 kN; the run gives 59.9924/59.9924.
    EXPECT_NEAR(sink.early_.kN(), 59.9924, 0.005);
    EXPECT_NEAR(sink.all_.kN(), 59.9941, 0.02);
    // no drift: the last 6000 s have the same mean as the first ones
    EXPECT_NEAR(sink.late_.kN(), sink.early_.kN(), 0.002);

    // 18 000 s = 1800 whole heave periods: the steady state repeats (the washout time constant
    // is 60 s, so any memory of the start is long gone). Before the fix x7 had moved 0.3 mm.
    const HeaveInput heave(p);
    EXPECT_EQ(sink.at24000.x[kX1HeavePos], heave.eval(24000.0).z);
    EXPECT_NEAR(sink.at24000.x[kX7CompPos], sink.at6000.x[kX7CompPos], 1e-6);
    EXPECT_NEAR(sink.at24000.s.bitLoad, sink.at6000.s.bitLoad, 5.0);  // N
}
