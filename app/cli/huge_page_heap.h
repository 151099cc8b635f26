// The CLI process's malloc heap on transparent huge pages (speed, issue 9; no equations).
//
// A fresh process pays a page fault for each 4 kB it touches first; on the virtual machines
// measured, ~12 us each. A `run --preset A3` touched ~150 pages of fresh heap and fresh
// mappings for the HF RMS's FFT tables (Eigen allocates them itself, 480 kB) and the solver's
// memory: ~2-3 ms of a ~46 ms process, against none in a sweep, where the memory is reused. Put on
// huge pages, these are one or two faults of a 2 MB page each (~60-150 us with the clearing).
//
// putHeapOnHugePages(), called first thing in main(), on the main thread before any other thread
// exists (it records the range once; prefaultHeap only reads it):
//   - raises malloc's mmap threshold to 32 MB, so that blocks up to that size (the FFT tables,
//     the metric window) come from the heap rather than from fresh mappings;
//   - raises the trim threshold, so that the heap keeps what it grew;
//   - moves the heap's top to a 2 MB boundary (a spacer block that is never touched), grows the
//     heap by kAdvisedBytes and advises that range as huge pages (madvise, advice only);
//   - sends HugePageAllocator's large blocks to the heap (LargeBlockSource::kHeap).
// Where the kernel has no huge page to give, the range falls back to 4 kB pages: as before.
// prefaultHeap(bytes), once a command knows how much it will use (run: the metric window),
// faults the range's first bytes in with one call (MADV_POPULATE_WRITE, Linux >= 5.14): on
// huge pages that is the same work done at once; on 4 kB pages it saves ~60 % of each fault.
// glibc on Linux only (mallopt, mallinfo2), not under the sanitizers (their own allocator);
// elsewhere it does nothing. Nothing here changes a result, only where memory lies.
#pragma once

#include <cstddef>
#include <cstdlib>  // defines __GLIBC__ (features.h)

#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(memory_sanitizer)
#define HEAVELAB_SANITIZED_MALLOC 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define HEAVELAB_SANITIZED_MALLOC 1
#endif
#if defined(__linux__) && defined(__GLIBC__) && !defined(HEAVELAB_SANITIZED_MALLOC)
#if __GLIBC_PREREQ(2, 33)
#define HEAVELAB_HUGE_PAGE_HEAP 1
#endif
#endif

namespace heavelab::cli {

// Whether this build does it at all (glibc >= 2.33 on Linux, no sanitizer allocator).
#if defined(HEAVELAB_HUGE_PAGE_HEAP)
inline constexpr bool kHugePageHeapBuilt = true;
#else
inline constexpr bool kHugePageHeapBuilt = false;
#endif

struct HugePageHeap {
    void* begin = nullptr;  // 2 MB-aligned start of the advised range (nullptr: not done)
    std::size_t bytes = 0;
};

// advised range: the window of a run up to ~1 h and its FFT; pages never touched cost nothing
inline constexpr std::size_t kAdvisedBytes = std::size_t{16} << 20;

HugePageHeap putHeapOnHugePages();
// Faults in min(bytes, advised) bytes from the range's start; nothing if there is no range.
void prefaultHeap(std::size_t bytes);

}  // namespace heavelab::cli
