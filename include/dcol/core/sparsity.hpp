// Sparsity patterns: lists of structurally nonzero (row, column) entries.
#pragma once

#include <vector>

namespace dcol {

struct SparseEntry {
  int row = 0;
  int col = 0;
  friend bool operator==(const SparseEntry& a, const SparseEntry& b) {
    return a.row == b.row && a.col == b.col;
  }
  friend bool operator<(const SparseEntry& a, const SparseEntry& b) {
    return a.row < b.row || (a.row == b.row && a.col < b.col);
  }
};

using SparsityPattern = std::vector<SparseEntry>;

}  // namespace dcol
