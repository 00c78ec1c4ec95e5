#ifndef PLATEBIF_IO_HEAP_TUNING_H_
#define PLATEBIF_IO_HEAP_TUNING_H_

namespace platebif {

// Keeps large freed blocks in the process heap instead of returning them to
// the kernel. glibc serves blocks >= 128 KiB by fresh mmaps and trims the
// heap top past a similar size, so every n x n (n >= 128) or nq x n
// temporary, and every GEMM packing buffer Eigen allocates inside a matrix
// product, is page-faulted in anew on each use: measured as a quarter of the
// cycles of an n = 128 strip trace, and 3.8x its wall time with the
// eigenvalues (bench/RESULTS.md). Raises the mmap threshold to 32 MiB and the
// trim threshold to 512 MiB: memory the process already freed stays reusable,
// its peak use does not change. Call once at the start of main(), before any
// allocation worth keeping; a no-op outside glibc. Process-wide by nature:
// only entry points (the CLI, the Python module, the benchmarks) call it.
// The per-step work no longer depends on it, whole runs still do (1.07-1.16
// times the CPU time without it: the blocks each refinement run allocates
// anew, bench/RESULTS.md, "Heap settings"), so the entry points keep it.
void KeepLargeBlocksOnHeap();

}  // namespace platebif

#endif  // PLATEBIF_IO_HEAP_TUNING_H_
