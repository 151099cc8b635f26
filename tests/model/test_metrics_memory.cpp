// MetricsRecorder::peakBytes() against what the recorder and its metrics() really allocate at
// their peak: every operator new of this process is counted here (usable sizes, so malloc's
// rounding is included), and the model's large blocks are sent through operator new
// (LargeBlockSource::kHeap, as heavelab-cli does). Its own executable: the counting replaces
// the global operator new, and each test runs in a process of its own.
#include <gtest/gtest.h>

#include <malloc.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "model/huge_page_allocator.h"
#include "model/metrics.h"
#include "model/scenario.h"
#include "model/simulation.h"

namespace {
std::atomic<long long> live{0}, peak{0};
void count(long long delta) {
    const long long now = live += delta;
    long long p = peak.load();
    while (now > p && !peak.compare_exchange_weak(p, now)) {
    }
}
}  // namespace

// Every replaceable form, so that no block is made by one allocator and freed by another
// (the sanitizers' runtime has its own operator new and would see the mix).
namespace {
void* counted(void* p) {
    if (p != nullptr) count(static_cast<long long>(malloc_usable_size(p)));
    return p;
}
void* plain(std::size_t bytes) {
    return counted(std::malloc(std::max<std::size_t>(bytes, 1)));
}
void* aligned(std::size_t bytes, std::align_val_t a) {
    const auto al = static_cast<std::size_t>(a);
    return counted(std::aligned_alloc(al, (std::max<std::size_t>(bytes, 1) + al - 1) / al * al));
}
void uncounted(void* p) noexcept {
    if (p == nullptr) return;
    count(-static_cast<long long>(malloc_usable_size(p)));
    std::free(p);
}
void* orThrow(void* p) {
    if (p == nullptr) throw std::bad_alloc();
    return p;
}
}  // namespace

void* operator new(std::size_t n) {
    return orThrow(plain(n));
}
void* operator new[](std::size_t n) {
    return orThrow(plain(n));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
    return plain(n);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
    return plain(n);
}
void* operator new(std::size_t n, std::align_val_t a) {
    return orThrow(aligned(n, a));
}
void* operator new[](std::size_t n, std::align_val_t a) {
    return orThrow(aligned(n, a));
}
void* operator new(std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return aligned(n, a);
}
void* operator new[](std::size_t n, std::align_val_t a, const std::nothrow_t&) noexcept {
    return aligned(n, a);
}
void operator delete(void* p) noexcept {
    uncounted(p);
}
void operator delete[](void* p) noexcept {
    uncounted(p);
}
void operator delete(void* p, std::size_t) noexcept {
    uncounted(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    uncounted(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    uncounted(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    uncounted(p);
}
void operator delete(void* p, std::align_val_t) noexcept {
    uncounted(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
    uncounted(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
    uncounted(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
    uncounted(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    uncounted(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
    uncounted(p);
}

namespace {

using namespace heavelab;

// Peak bytes allocated while a recorder records the run of p and computes its metrics.
struct Measured {
    long long peakBytes;
    std::size_t estimate;
    long samples;
};
Measured measure(const Params& p) {
    EXPECT_TRUE(setLargeBlockSource(LargeBlockSource::kHeap));
    Simulation sim(p);
    const long long before = live.load();
    peak.store(before);
    std::size_t estimate = 0;
    long samples = 0;
    {
        MetricsRecorder rec(p);
        estimate = rec.peakBytes();
        sim.advanceTo(p[P::t_end], rec);
        const MetricList m = rec.metrics();
        EXPECT_TRUE(std::isfinite(metricValue(m, "bit_hf_rms_kN")));
        samples = static_cast<long>(rec.count());
    }
    return {peak.load() - before, estimate, samples};
}

// The estimate may err by malloc's rounding and the run's own small blocks (samples, events,
// the metric list's strings), not by a buffer: 1 % + 64 kB (measured: 4-24 kB over).
void expectClose(const Measured& m) {
    const double tol = 0.01 * static_cast<double>(m.estimate) + 65536.0;
    EXPECT_NEAR(static_cast<double>(m.peakBytes), static_cast<double>(m.estimate), tol)
        << m.samples << " window samples";
}

TEST(MetricsMemory, PeakOfA300sRunMatchesTheEstimate) {
    const Params p = presetById("A3").params;  // window [100, 300) s at 5 ms: 40 000 samples
    const Measured m = measure(p);
    EXPECT_EQ(m.samples, 40000);
    EXPECT_EQ(m.estimate, 44u * 40000u);  // 16 B stored + 28 B for the HF RMS, per sample
    expectClose(m);
}

// n = 20 001 is odd: Eigen's FFT takes its generic path (n twiddles and an n-long buffer)
TEST(MetricsMemory, PeakOfAnOddWindowMatchesTheEstimate) {
    Params p = presetById("A3").params;
    p.set(P::t_end, 200.005);
    const Measured m = measure(p);
    EXPECT_EQ(m.samples, 20001);
    EXPECT_EQ(m.estimate, 64u * 20001u);  // 16 B stored + 48 B
    expectClose(m);
}

// 1 250 000 samples: more than the recorder reserves (2^20), so the columns grow to 2^21
TEST(MetricsMemory, PeakOfAWindowBeyondTheReserveMatchesTheEstimate) {
    Params p = presetById("A3").params;
    p.set(P::dt_out, 1.6e-4);
    const Measured m = measure(p);
    EXPECT_EQ(m.samples, 1250000);
    EXPECT_EQ(m.estimate, 16u * (1u << 21) + 28u * 1250000u);
    expectClose(m);
}

}  // namespace
