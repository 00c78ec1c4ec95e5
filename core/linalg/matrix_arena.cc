#include "core/linalg/matrix_arena.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace platebif {

Eigen::Map<Eigen::MatrixXd> MatrixArena::Matrix(int slot, Eigen::Index rows, Eigen::Index cols) {
  if (slot < 0 || rows < 0 || cols < 0) {
    throw std::invalid_argument("MatrixArena::Matrix: slot " + std::to_string(slot) + ", " + std::to_string(rows) +
                                " x " + std::to_string(cols) + ". Violated: all >= 0");
  }
  if (static_cast<std::size_t>(slot) >= slots_.size()) slots_.resize(slot + 1);
  Block& block = slots_[slot];
  const std::size_t needed = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (needed > block.capacity) {
    block.data.reset();  // released before the larger block is taken
    block.capacity = std::max(needed, kGrowthFactor * block.capacity);
    // Uninitialized: no page is touched here.
    block.data.reset(static_cast<double*>(Eigen::internal::aligned_malloc(block.capacity * sizeof(double))));
  }
  return Eigen::Map<Eigen::MatrixXd>(block.data.get(), rows, cols);
}

std::size_t MatrixArena::Capacity() const {
  std::size_t total = 0;
  for (const Block& block : slots_) total += block.capacity;
  return total;
}

}  // namespace platebif
