// The process's heap, tuned for a solver called every control step. Ipopt's MUMPS
// allocates and frees its work arrays (megabytes) in every solve; with glibc's defaults
// those come from mmap and go back with munmap, or the heap top is trimmed and grown again,
// so every control step pays page faults and page-table work in the kernel (measured in
// docs/performance.md, "The heap"). Called first thing by every program that steps
// controllers (the CLI, the benches): blocks below 32 MiB come from the heap, and up to
// 128 MiB of free heap is kept rather than returned. Results are unchanged (no number
// depends on where memory lives); a process holds at most that much more memory.
// No effect on a C library other than glibc.
#pragma once

namespace mixsim {

void TuneAllocatorForRepeatedSolves();

}  // namespace mixsim
