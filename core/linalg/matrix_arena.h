#ifndef PLATEBIF_CORE_LINALG_MATRIX_ARENA_H_
#define PLATEBIF_CORE_LINALG_MATRIX_ARENA_H_

#include <cstddef>
#include <memory>
#include <vector>

#include <Eigen/Dense>

namespace platebif {

// Caller-owned storage for the scratch matrices of a series of computations
// of growing size (the refinement runs of a mode estimate): each slot keeps
// the largest block asked of it, so a later, larger run writes into pages
// already faulted in instead of a fresh block of a new size, which the C
// library serves by mmap and unmaps on free under its default thresholds
// (bench/RESULTS.md, "Heap settings"). A slot that must grow takes
// kGrowthFactor times what it had (or what is asked, if more): its pages are
// faulted in only as they are written, and a series whose sizes grow by less
// than that per run reallocates every few runs. One user at a time.
class MatrixArena {
 public:
  static constexpr std::size_t kGrowthFactor = 4;

  // A rows x cols matrix over slot `slot`'s storage, contents unspecified;
  // valid until the next Matrix call for the same slot.
  Eigen::Map<Eigen::MatrixXd> Matrix(int slot, Eigen::Index rows, Eigen::Index cols);
  // Doubles held over all slots (for tests).
  std::size_t Capacity() const;

 private:
  // Aligned as Eigen aligns its own matrices (EIGEN_DEFAULT_ALIGN_BYTES), so
  // a vectorized kernel splits a Map's columns where it splits a MatrixXd's:
  // the same numbers bit for bit.
  struct AlignedFree {
    void operator()(double* data) const { Eigen::internal::aligned_free(data); }
  };
  struct Block {
    std::unique_ptr<double[], AlignedFree> data;
    std::size_t capacity = 0;
  };
  std::vector<Block> slots_;
};

}  // namespace platebif

#endif  // PLATEBIF_CORE_LINALG_MATRIX_ARENA_H_
