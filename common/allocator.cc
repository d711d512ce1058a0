#include "common/allocator.h"

#include <cstdlib>  // defines __GLIBC__ on glibc, before the test below

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace mixsim {

void TuneAllocatorForRepeatedSolves() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // glibc's largest (HEAP_MAX_SIZE / 2 on 64 bits)
  mallopt(M_TRIM_THRESHOLD, 128 << 20);
  mallopt(M_TOP_PAD, 16 << 20);
#endif
}

}  // namespace mixsim
