#include "core/large_pages.h"

#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <new>

#if defined(__SANITIZE_ADDRESS__)
#define SPH_OWN_OPERATOR_NEW 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SPH_OWN_OPERATOR_NEW 0
#endif
#endif
#ifndef SPH_OWN_OPERATOR_NEW
#define SPH_OWN_OPERATOR_NEW 1
#endif

namespace sph {

void adviseLargePages(void* p, std::size_t bytes) {
  const std::uintptr_t extent = std::uintptr_t{2} << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + extent - 1) & ~(extent - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(extent - 1);
  // Advice only: where the kernel has no transparent huge pages it fails, and the memory
  // keeps its 4 KiB pages.
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
}

bool largePagesAdvised() {
  return SPH_OWN_OPERATOR_NEW != 0;
}

std::string transparentHugePageMode() {
  // "always [madvise] never": the bracketed word is the mode.
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string line;
  if (!std::getline(in, line)) return "";
  const size_t open = line.find('['), close = line.find(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return "";
  return line.substr(open + 1, close - open - 1);
}

}  // namespace sph

#if SPH_OWN_OPERATOR_NEW
// The replaceable global operator new ([new.delete.single]): malloc, as the standard one, and
// the advice for large blocks. The standard operator delete (free) and the other forms of new
// (nothrow, arrays), which call this one, stay as they are.
void* operator new(std::size_t bytes) {
  for (;;) {
    if (void* p = std::malloc(bytes == 0 ? 1 : bytes)) {
      if (bytes >= sph::kLargeAllocation) sph::adviseLargePages(p, bytes);
      return p;
    }
    std::new_handler handler = std::get_new_handler();
    if (!handler) throw std::bad_alloc();
    handler();
  }
}
#endif
