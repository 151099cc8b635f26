// Convergence: rtol 1e-8 vs 1e-10 agree on the p-p metrics to 0.02 kN (bit, rope)
// and 0.06 mm (displacements); the regularisation v_eps sensitivity has the documented sign and size.
#include <gtest/gtest.h>

#include <string>

#include "tests/model/preset_runs.h"

using namespace heavelab;
using heavelab::test::runPreset;

namespace {
Params withTol(const char* id, double rtol, double atol) {
    Params p = presetById(id).params;
    p.set(P::rtol, rtol);
    p.set(P::atol, atol);
    return p;
}
}  // namespace

class Convergence : public ::testing::TestWithParam<const char*> {};

TEST_P(Convergence, TightTolerancesAgreeOnPeakToPeak) {
    const auto a = runPreset(withTol(GetParam(), 1e-8, 1e-9));
    const auto b = runPreset(withTol(GetParam(), 1e-10, 1e-11));
    for (const char* k : {"bit_pp_kN", "rope_pp_kN", "act_force_pp_kN"})
        EXPECT_NEAR(a.m(k), b.m(k), 0.02) << k;
    for (const char* k : {"bit_disp_pp_mm", "comp_disp_pp_mm", "block_disp_pp_mm"})
        EXPECT_NEAR(a.m(k), b.m(k), 0.06) << k;
    EXPECT_NEAR(a.m("bit_mean_kN"), b.m("bit_mean_kN"), 0.005);
}

INSTANTIATE_TEST_SUITE_P(Presets, Convergence, ::testing::Values("P0", "A1", "A3", "I1"));

// Regularisation sensitivity: v_eps 1e-3 -> 4e-3 m/s lowers the active rope p-p by about 0.95 kN.
TEST(Regularisation, WiderFrictionBandLowersTheRopeSpike) {
    Params p = presetById("A1").params;
    const auto base = runPreset(p);
    p.set(P::v_eps, 4e-3);
    const auto wide = runPreset(p);
    const double d = wide.m("rope_pp_kN") - base.m("rope_pp_kN");
    EXPECT_LT(d, -0.5);
    EXPECT_GT(d, -1.5);
    EXPECT_NEAR(wide.m("bit_pp_kN"), base.m("bit_pp_kN"), 0.1);
}
