// Allocator for the metrics window and the HF RMS buffers (speed, issue 9; no equations).
// A fresh process pays a page fault for every 4 kB it touches first, ~12-17 us each on the
// virtual machines measured: the ~1.3 MB of a 300 s window were ~320 faults, ~5 ms of a
// `heavelab-cli run`. Blocks of >= 256 kB are therefore taken from 2 MB-aligned anonymous
// mappings advised as transparent huge pages (one fault per 2 MB where the kernel offers them;
// plain pages elsewhere), and freed blocks are kept per thread for the next run, so a sweep
// reuses memory that is already mapped. Smaller blocks go to operator new.
#pragma once

#include <cstddef>
#include <new>

namespace heavelab {

namespace detail {
void* allocateLarge(std::size_t bytes);           // nullptr on failure
void deallocateLarge(void* p, std::size_t bytes);
inline constexpr std::size_t kLargeBlockBytes = std::size_t{256} << 10;
}  // namespace detail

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
