#pragma once
/// @file heap_reuse.hpp
/// Keeps LibTorch's large activations in the process heap between forward passes.
///
/// glibc serves blocks above its mmap threshold (at most 32 MiB, even when it adapts) with a
/// fresh mmap and returns them on free, so every training step and every forward pass faulted
/// in its activations again, zeroing each page in the kernel: a batch-16 step on empty-32-32/400
/// took 15 s of which most was system time, and 2.5 s with freed memory kept for reuse.

namespace lnslab {

/// Makes glibc serve every allocation from its heap and never give freed memory back to the
/// system, for the rest of the process (the peak stays resident; it is what the next step
/// needs). Does nothing where the C library is not glibc.
void keep_freed_memory_for_reuse();

}  // namespace lnslab
