#pragma once
#include <cstddef>
#include <string>

namespace sph {

// Large arrays (the particle store's fields, the pair loop's arrays, the neighbour structures)
// are asked of the kernel in 2 MiB pages (transparent huge pages): a pass over a million
// particles touches thousands of 4 KiB pages per array, and their address translations miss
// the TLB. Linux gives such pages to memory marked with madvise(MADV_HUGEPAGE) where
// /sys/kernel/mm/transparent_hugepage/enabled is "madvise", and to all memory where it is
// "always"; "never" gives none.
//
// The program's operator new marks the whole 2 MiB extents of every allocation of at least
// kLargeAllocation bytes (large_pages.cpp): the particle fields from about half a million
// particles on; a smaller block spans at most one whole extent. The blocks stay malloc's own,
// where they would be: blocks aligned to 2 MiB (posix_memalign) kept a 3D scene's resident set
// a quarter larger. Not in sanitizer builds, whose allocator is their own.
inline constexpr std::size_t kLargeAllocation = std::size_t{4} << 20;

// Marks the whole 2 MiB extents within [p, p + bytes) for 2 MiB pages; the kernel backs each
// with one page when it is first touched.
void adviseLargePages(void* p, std::size_t bytes);

// Whether this build's operator new marks large allocations (false under the sanitizers).
bool largePagesAdvised();

// The kernel's transparent huge page mode ("always", "madvise", "never"), or "" where it
// cannot be read.
std::string transparentHugePageMode();

}  // namespace sph
