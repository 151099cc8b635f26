// Fast serial N_Vector operations for CVODE (speed only: docs/performance.md). The same
// element-wise formulas as SUNDIALS' serial vector, as plain loops with the state's length as a
// constant, in an AVX2 build chosen at run time where the CPU has it. Against the stock serial
// N_Vector with fused operations, an A3 run takes ~17 % less CPU time (~6 % of it from AVX2).
// Results are bit for bit those of the stock serial N_Vector (same operations and special cases,
// same order, no FMA); tests/model/solver/ checks that for every operation.
#pragma once

#include <sundials/sundials_nvector.h>

namespace heavelab {

enum class VectorKernels { kBaseline, kAvx2 };  // x86-64 baseline (SSE2) or AVX2 code

bool vectorKernelsAvailable(VectorKernels k);  // compiled in and supported by this CPU
VectorKernels bestVectorKernels();             // AVX2 where available
const char* vectorKernelsName(VectorKernels k);

// Replaces the hot operations of a serial N_Vector; clones made by CVODE inherit them.
// Unavailable kernels fall back to the baseline ones.
void installFastVectorOps(N_Vector v, VectorKernels k = bestVectorKernels());

// w_i = 1 / (rtol |y_i| + atol), as CVODE's scalar tolerances compute it; false (w undefined)
// when some rtol |y_i| + atol is not positive.
bool scalarErrorWeights(N_Vector y, N_Vector w, double rtol, double atol,
                        VectorKernels k = bestVectorKernels());

}  // namespace heavelab
