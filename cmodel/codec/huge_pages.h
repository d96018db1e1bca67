// Asking the kernel for transparent huge pages on a large buffer before it is first written: each
// first touch of a 4 KiB page of a fresh buffer is a page fault, which costs more than filling the
// page (on Linux with transparent_hugepage "madvise"; elsewhere, and when refused, nothing changes).
#pragma once

#include <cstddef>
#include <cstdint>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace famc {

// Advice only: the whole 2 MiB pages inside [data, data + size).
inline void advise_huge_pages(const void* data, size_t size) {
#ifdef MADV_HUGEPAGE
  constexpr uintptr_t kHuge = uintptr_t{1} << 21;
  const uintptr_t begin = (reinterpret_cast<uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (reinterpret_cast<uintptr_t>(data) + size) & ~(kHuge - 1);
  if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)size;
#endif
}

}  // namespace famc
