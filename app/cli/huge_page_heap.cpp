// The CLI's heap on huge pages; see huge_page_heap.h (no equations).
#include "cli/huge_page_heap.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include "model/huge_page_allocator.h"

#if defined(HEAVELAB_HUGE_PAGE_HEAP)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace heavelab::cli {

#if defined(HEAVELAB_HUGE_PAGE_HEAP)

namespace {
constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
constexpr std::uintptr_t kChunkHeader = 2 * sizeof(std::size_t);  // glibc: prev_size, size
#if !defined(MADV_POPULATE_WRITE)
constexpr int MADV_POPULATE_WRITE = 23;  // Linux 5.14; older kernels refuse it (EINVAL): no harm
#endif
// Called through volatile pointers: these blocks are never used, only their effect on the heap's
// layout is, and compilers may drop an allocation whose memory is not used (clang does).
void* (*volatile heapAlloc)(std::size_t) = std::malloc;
void (*volatile heapFree)(void*) = std::free;
HugePageHeap heapRange;  // set once by putHeapOnHugePages, on the main thread before any other
}  // namespace

HugePageHeap putHeapOnHugePages() {
    if (mallopt(M_MMAP_THRESHOLD, 32 << 20) == 0 || mallopt(M_TRIM_THRESHOLD, 64 << 20) == 0)
        return {};
    // The main arena's top chunk ends at the program break and is keepcost long (glibc's
    // mallinfo2). A block from the top starts at the top; one that ends a chunk header short of
    // the next 2 MB boundary makes the next block's data start on it. The spacer is never
    // written, so its pages are never faulted in. Should malloc serve it from a free list
    // instead (none that large exists at start-up), the range is still advised, only not used
    // first: slower, never wrong.
    const auto brk = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const std::uintptr_t top = brk - mallinfo2().keepcost;
    std::uintptr_t begin = (top + kHuge - 1) & ~(kHuge - 1);
    if (begin - top < 4 * kChunkHeader) begin += kHuge;  // too short for a block of its own
    void* spacer = heapAlloc(begin - top - 2 * kChunkHeader);
    // grow the heap past the range before advising it (a page touched first would keep the
    // 2 MB range on 4 kB pages); freeing the block gives the range back to the top chunk
    void* reserve = heapAlloc(kAdvisedBytes);
    if (spacer == nullptr || reserve == nullptr ||
        reinterpret_cast<std::uintptr_t>(sbrk(0)) < begin + kAdvisedBytes) {
        heapFree(reserve);
        heapFree(spacer);
        return {};
    }
    const bool advised = madvise(reinterpret_cast<void*>(begin), kAdvisedBytes, MADV_HUGEPAGE) == 0;
    heapFree(reserve);  // the spacer stays: untouched virtual memory below begin
    if (!advised) return {};
    setLargeBlockSource(LargeBlockSource::kHeap);
    heapRange = {reinterpret_cast<void*>(begin), kAdvisedBytes};
    return heapRange;
}

void prefaultHeap(std::size_t bytes) {
    if (heapRange.begin == nullptr) return;
    bytes = (std::min(bytes, heapRange.bytes) + kHuge - 1) & ~(kHuge - 1);  // whole huge pages
    madvise(heapRange.begin, bytes, MADV_POPULATE_WRITE);  // advice: a refusal changes nothing
}

#else

HugePageHeap putHeapOnHugePages() {
    return {};
}
void prefaultHeap(std::size_t) {}

#endif

}  // namespace heavelab::cli
