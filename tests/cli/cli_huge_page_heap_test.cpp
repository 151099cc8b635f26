// heavelab-cli's heap on huge pages (app/cli/huge_page_heap.h). Each test runs in a process of
// its own (gtest_discover_tests), as the CLI calls putHeapOnHugePages() once at start-up.
// Checked against the kernel's own account (/proc/self/smaps, getrusage), not against the code.
#include <gtest/gtest.h>

#include <sys/resource.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/huge_page_heap.h"
#include "model/huge_page_allocator.h"

namespace {

using heavelab::HugePageAllocator;
using heavelab::LargeBlockSource;
using heavelab::cli::HugePageHeap;
using heavelab::cli::putHeapOnHugePages;

constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
// through volatile pointers: a compiler may drop or fold an allocation it sees unused
void* (*volatile allocate)(std::size_t) = std::malloc;
void (*volatile release)(void*) = std::free;

// Where the build does it, it must succeed (a failure would silently cost the speed); where
// it does not (the sanitizers' allocator, no glibc), it must do nothing.
HugePageHeap heapChecked() {
    const HugePageHeap h = putHeapOnHugePages();
    if (heavelab::cli::kHugePageHeapBuilt) {
        EXPECT_NE(h.begin, nullptr);
    } else {
        EXPECT_EQ(h.begin, nullptr);
    }
    return h;
}

bool inside(const void* p, const HugePageHeap& h) {
    const auto a = reinterpret_cast<std::uintptr_t>(p);
    const auto b = reinterpret_cast<std::uintptr_t>(h.begin);
    return a >= b && a < b + h.bytes;
}

// The smaps entry of the mapping that holds address a: "THPeligible" and its range.
struct Mapping {
    std::uintptr_t lo = 0, hi = 0;
    int thpEligible = -1;
    long anonHugeKb = 0;  // of this process, in this mapping
};
Mapping mappingOf(std::uintptr_t a) {
    std::ifstream smaps("/proc/self/smaps");
    std::string line;
    Mapping found;
    bool in = false;
    while (std::getline(smaps, line)) {
        std::uintptr_t lo = 0, hi = 0;
        char dash = 0;
        std::istringstream head(line);
        if (head >> std::hex >> lo >> dash >> hi && dash == '-' &&
            line.find(':') > line.find(' ')) {
            in = a >= lo && a < hi;
            if (in) found = {lo, hi, -1};
            continue;
        }
        if (in && line.rfind("THPeligible:", 0) == 0)
            found.thpEligible = std::stoi(line.substr(12));
        if (in && line.rfind("AnonHugePages:", 0) == 0)
            found.anonHugeKb = std::stol(line.substr(14));
    }
    return found;
}

long minorFaults() {
    rusage ru{};
    getrusage(RUSAGE_SELF, &ru);
    return ru.ru_minflt;
}

TEST(HugePageHeap, TheNextLargeBlockStartsTheAdvisedRangeOnA2MbBoundary) {
    const HugePageHeap h = heapChecked();
    if (!heavelab::cli::kHugePageHeapBuilt) GTEST_SKIP() << "not built for this platform";
    if (h.begin == nullptr) return;  // failed above
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(h.begin) % kHuge, 0u);
    EXPECT_EQ(h.bytes, heavelab::cli::kAdvisedBytes);
    // 300 kB is above glibc's default mmap threshold (128 kB): it comes from the heap only
    // with the raised threshold, and from the range's first byte only if the spacer fits
    void* p = allocate(300 << 10);
    EXPECT_EQ(p, h.begin);
    release(p);
    // the kernel's view: one mapping covers the range, and huge pages may back it
    const Mapping m = mappingOf(reinterpret_cast<std::uintptr_t>(h.begin));
    EXPECT_LE(m.lo, reinterpret_cast<std::uintptr_t>(h.begin));
    EXPECT_GE(m.hi, reinterpret_cast<std::uintptr_t>(h.begin) + h.bytes);
    if (m.thpEligible == -1) GTEST_SKIP() << "this kernel's smaps has no THPeligible";
    std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string modes;
    std::getline(mode, modes);
    if (modes.find("[never]") != std::string::npos) GTEST_SKIP() << "huge pages are off here";
    EXPECT_EQ(m.thpEligible, 1);
}

TEST(HugePageHeap, LargeBlocksOfTheModelComeFromTheHeapAndStayThere) {
    const HugePageHeap h = heapChecked();
    if (!heavelab::cli::kHugePageHeapBuilt) GTEST_SKIP() << "not built for this platform";
    if (h.begin == nullptr) return;  // failed above
    EXPECT_EQ(heavelab::largeBlockSource(), LargeBlockSource::kHeap);
    {
        // a 300 s run's metric column: 40 000 samples, 320 kB
        std::vector<double, HugePageAllocator<double>> column(40000, 1.0);
        EXPECT_TRUE(inside(column.data(), h));
        // a block exists: the source can no longer change (it must be freed where it came from)
        EXPECT_FALSE(heavelab::setLargeBlockSource(LargeBlockSource::kMappings));
        EXPECT_TRUE(heavelab::setLargeBlockSource(LargeBlockSource::kHeap));
        EXPECT_EQ(heavelab::largeBlockSource(), LargeBlockSource::kHeap);
    }
    std::vector<double, HugePageAllocator<double>> again(40000, 2.0);
    EXPECT_TRUE(inside(again.data(), h));  // the freed block's memory, reused
}

// The point of it all: where the kernel grants the huge page, touching 2 MB of the range costs
// a fault or two instead of 512. Skipped where it fell back to 4 kB pages (a fragmented host).
TEST(HugePageHeap, Touching2MbOfTheRangeCostsAFewFaultsWhereAHugePageIsGranted) {
    const HugePageHeap h = heapChecked();
    if (!heavelab::cli::kHugePageHeapBuilt) GTEST_SKIP() << "not built for this platform";
    if (h.begin == nullptr) return;  // failed above
    auto* p = static_cast<volatile char*>(allocate(kHuge));  // [begin, begin + 2 MB)
    ASSERT_EQ(const_cast<char*>(p), h.begin);
    const long faultsBefore = minorFaults();
    for (std::size_t i = 0; i < kHuge; i += 4096) p[i] = 1;
    const long faults = minorFaults() - faultsBefore;
    const long hugeKb = mappingOf(reinterpret_cast<std::uintptr_t>(h.begin)).anonHugeKb;
    release(const_cast<char*>(p));
    if (hugeKb < 2048) GTEST_SKIP() << "no huge page granted here (" << faults << " faults)";
    EXPECT_LE(faults, 4) << hugeKb << " kB on huge pages";
}

}  // namespace
