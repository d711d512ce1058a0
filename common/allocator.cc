#include "common/allocator.h"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace mixsim {

void TuneAllocatorForRepeatedSolves() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
#endif
}

}  // namespace mixsim
