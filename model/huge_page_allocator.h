// Allocator for the metrics window and the HF RMS buffers (speed, issue 9; no equations).
// A fresh process pays a page fault for every 4 kB it touches first, ~12-17 us each on the
// virtual machines measured: the ~1.3 MB of a 300 s window were ~320 faults, ~5 ms of a
// `heavelab-cli run`. Blocks of >= 256 kB are therefore taken from 2 MB-aligned anonymous
// mappings advised as transparent huge pages (one fault per 2 MB where the kernel offers them;
// plain pages elsewhere), and freed blocks are kept per thread for the next run, so a sweep
// reuses memory that is already mapped. Smaller blocks go to operator new.
// A process whose malloc heap is itself on huge pages (heavelab-cli, app/cli/huge_page_heap.h)
// takes its large blocks from the heap instead: each mapping of their own would cost it one more
// 2 MB page to fault and clear, where the heap's pages hold several blocks.
#pragma once

#include <cstddef>
#include <new>

namespace heavelab {

namespace detail {
void* allocateLarge(std::size_t bytes);           // nullptr on failure
void deallocateLarge(void* p, std::size_t bytes);
inline constexpr std::size_t kLargeBlockBytes = std::size_t{256} << 10;
}  // namespace detail

enum class LargeBlockSource {
    kMappings,  // default: 2 MB-aligned mappings advised as huge pages, kept per thread
    kHeap,      // operator new (for a process that has put its heap on huge pages)
};
// Process-wide, set once at start-up: false (nothing changed) once a large block exists, since
// a block must go back where it came from.
bool setLargeBlockSource(LargeBlockSource source);
LargeBlockSource largeBlockSource();

template <class T>
struct HugePageAllocator {
    using value_type = T;
    HugePageAllocator() = default;
    template <class U>
    HugePageAllocator(const HugePageAllocator<U>&) noexcept {}

    T* allocate(std::size_t n) {
        const std::size_t bytes = n * sizeof(T);
        if (bytes >= detail::kLargeBlockBytes) {
            if (void* p = detail::allocateLarge(bytes)) return static_cast<T*>(p);
            throw std::bad_alloc();
        }
        return static_cast<T*>(::operator new(bytes));
    }
    void deallocate(T* p, std::size_t n) noexcept {
        const std::size_t bytes = n * sizeof(T);
        if (bytes >= detail::kLargeBlockBytes) detail::deallocateLarge(p, bytes);
        else ::operator delete(p);
    }
    template <class U>
    bool operator==(const HugePageAllocator<U>&) const noexcept { return true; }
};

}  // namespace heavelab
