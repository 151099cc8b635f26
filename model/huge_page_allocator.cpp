// Large blocks for HugePageAllocator; see huge_page_allocator.h (no equations).
#include "huge_page_allocator.h"

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace heavelab {
namespace {
std::atomic<LargeBlockSource> source{LargeBlockSource::kMappings};
std::atomic<bool> largeBlockMade{false};
}  // namespace

bool setLargeBlockSource(LargeBlockSource s) {
    if (largeBlockMade.load()) return s == source.load();
    source.store(s);
    return true;
}

LargeBlockSource largeBlockSource() { return source.load(); }

}  // namespace heavelab

namespace heavelab::detail {
namespace {

constexpr std::size_t kHuge = std::size_t{2} << 20;

std::size_t roundUp(std::size_t bytes) { return (bytes + kHuge - 1) & ~(kHuge - 1); }

// Freed blocks of this thread, for the next run (a sweep worker, the GUI worker).
struct Cache {
    struct Block {
        void* p;
        std::size_t bytes;  // rounded size
    };
    std::vector<Block> blocks;
    ~Cache() {
        for (const Block& b : blocks) release(b.p, b.bytes);
    }
    static void release(void* p, std::size_t bytes) {
#if defined(__linux__)
        munmap(p, bytes);
#else
        std::free(p);
        (void)bytes;
#endif
    }
};
constexpr std::size_t kMaxCached = 8;
thread_local Cache cache;

void* mapAligned(std::size_t bytes) {
#if defined(__linux__)
    // map one huge page more, then trim to a 2 MB-aligned range
    void* raw = mmap(nullptr, bytes + kHuge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS,
                     -1, 0);
    if (raw == MAP_FAILED) return nullptr;
    const auto a = reinterpret_cast<std::uintptr_t>(raw);
    const std::uintptr_t lo = (a + kHuge - 1) & ~(kHuge - 1);
    if (lo > a) munmap(raw, lo - a);
    const std::uintptr_t end = a + bytes + kHuge;
    if (end > lo + bytes) munmap(reinterpret_cast<void*>(lo + bytes), end - (lo + bytes));
    void* p = reinterpret_cast<void*>(lo);
#if defined(MADV_HUGEPAGE)
    madvise(p, bytes, MADV_HUGEPAGE);  // advice only: ignored where huge pages are off
#endif
    return p;
#else
    return std::aligned_alloc(kHuge, bytes);
#endif
}

}  // namespace

void* allocateLarge(std::size_t bytes) {
    largeBlockMade.store(true);
    if (source.load(std::memory_order_relaxed) == LargeBlockSource::kHeap)
        return ::operator new(bytes, std::nothrow);
    const std::size_t size = roundUp(bytes);
    auto& blocks = cache.blocks;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        if (blocks[i].bytes == size) {
            void* p = blocks[i].p;
            blocks.erase(blocks.begin() + static_cast<std::ptrdiff_t>(i));
            return p;
        }
    }
    return mapAligned(size);
}

void deallocateLarge(void* p, std::size_t bytes) {
    if (source.load(std::memory_order_relaxed) == LargeBlockSource::kHeap) {
        ::operator delete(p);
        return;
    }
    const std::size_t size = roundUp(bytes);
    auto& blocks = cache.blocks;
    if (blocks.size() < kMaxCached) {
        blocks.push_back({p, size});
        return;
    }
    Cache::release(p, size);
}

}  // namespace heavelab::detail
