// See serial_vector_ops.h. No model equations here: z = a x + b y, z = c x, sum (x w)^2, ...
#include "model/solver/serial_vector_ops.h"

#include "model/physics/state.h"

#include <nvector/nvector_serial.h>

#include <cmath>
#include <type_traits>

namespace heavelab {
namespace {

inline double* at(N_Vector v) { return NV_DATA_S(v); }
inline sunindextype len(N_Vector v) { return NV_LENGTH_S(v); }
constexpr auto kStateLength = static_cast<sunindextype>(kStateSize);  // other lengths work too
constexpr std::integral_constant<sunindextype, kStateLength> kFixed{};

namespace baseline {
#define HEAVELAB_NV_TARGET
#include "model/solver/serial_vector_kernels.inc"
#undef HEAVELAB_NV_TARGET
}  // namespace baseline

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define HEAVELAB_NV_HAVE_AVX2 1
namespace avx2 {
#define HEAVELAB_NV_TARGET __attribute__((target("avx2")))
#include "model/solver/serial_vector_kernels.inc"
#undef HEAVELAB_NV_TARGET
}  // namespace avx2
#endif

bool cpuHasAvx2() {
#ifdef HEAVELAB_NV_HAVE_AVX2
    static const bool has = __builtin_cpu_supports("avx2") != 0;
    return has;
#else
    return false;
#endif
}

bool useAvx2(VectorKernels k) { return k == VectorKernels::kAvx2 && cpuHasAvx2(); }

}  // namespace

bool vectorKernelsAvailable(VectorKernels k) {
    return k == VectorKernels::kBaseline || cpuHasAvx2();
}

VectorKernels bestVectorKernels() {
    return cpuHasAvx2() ? VectorKernels::kAvx2 : VectorKernels::kBaseline;
}

const char* vectorKernelsName(VectorKernels k) {
    return k == VectorKernels::kAvx2 ? "avx2" : "baseline";
}

void installFastVectorOps(N_Vector v, VectorKernels k) {
#ifdef HEAVELAB_NV_HAVE_AVX2
    if (useAvx2(k)) {
        avx2::install(v);
        return;
    }
#endif
    (void)k;
    baseline::install(v);
}

bool scalarErrorWeights(N_Vector y, N_Vector w, double rtol, double atol, VectorKernels k) {
#ifdef HEAVELAB_NV_HAVE_AVX2
    if (useAvx2(k)) return avx2::errorWeights(y, w, rtol, atol);
#endif
    (void)k;
    return baseline::errorWeights(y, w, rtol, atol);
}

}  // namespace heavelab
