#include "dcol/linalg/sparse_ldlt.hpp"

#include "dcol/core/vector_clones.hpp"

#include <suitesparse/amd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>

namespace dcol::linalg {
namespace {

// Compressed columns of the lower triangle of P A Pᵀ (diagonal included), where inverse[i] is the
// position of original index i; value[k] is the input entry each one came from.
void permuted_lower(int n, const std::vector<int>& entry_row, const std::vector<int>& entry_column,
                    const std::vector<int>& inverse, std::vector<int>& start, std::vector<int>& row,
                    std::vector<int>& value) {
  const int nnz = static_cast<int>(entry_row.size());
  start.assign(n + 1, 0);
  for (int k = 0; k < nnz; ++k) {
    ++start[std::min(inverse[entry_row[k]], inverse[entry_column[k]]) + 1];
  }
  for (int j = 0; j < n; ++j) start[j + 1] += start[j];
  row.resize(nnz);
  value.resize(nnz);
  std::vector<int> next(start.begin(), start.end() - 1);
  for (int k = 0; k < nnz; ++k) {
    const int a = inverse[entry_row[k]];
    const int b = inverse[entry_column[k]];
    const int slot = next[std::min(a, b)]++;
    row[slot] = std::max(a, b);
    value[slot] = k;
  }
}

// Elimination tree of a pattern given by its lower triangle's columns (Liu's algorithm with path
// compression, which visits the upper triangle by columns: column i holds the k < i of row i).
std::vector<int> elimination_tree(int n, const std::vector<int>& start,
                                  const std::vector<int>& row) {
  std::vector<int> upper_start(n + 1, 0);
  for (int j = 0; j < n; ++j) {
    for (int k = start[j]; k < start[j + 1]; ++k) {
      if (row[k] > j) ++upper_start[row[k] + 1];
    }
  }
  for (int i = 0; i < n; ++i) upper_start[i + 1] += upper_start[i];
  std::vector<int> upper_row(upper_start[n]);
  std::vector<int> next(upper_start.begin(), upper_start.end() - 1);
  for (int j = 0; j < n; ++j) {
    for (int k = start[j]; k < start[j + 1]; ++k) {
      if (row[k] > j) upper_row[next[row[k]]++] = j;
    }
  }
  std::vector<int> parent(n, -1), ancestor(n, -1);
  for (int i = 0; i < n; ++i) {
    for (int k = upper_start[i]; k < upper_start[i + 1]; ++k) {
      int j = upper_row[k];
      while (j != -1 && j < i) {
        const int up = ancestor[j];
        ancestor[j] = i;
        if (up == -1) parent[j] = i;
        j = up;
      }
    }
  }
  return parent;
}

std::vector<int> postorder(int n, const std::vector<int>& parent) {
  std::vector<int> head(n, -1), sibling(n, -1);
  for (int j = n - 1; j >= 0; --j) {
    if (parent[j] != -1) {
      sibling[j] = head[parent[j]];
      head[parent[j]] = j;
    }
  }
  std::vector<int> order;
  order.reserve(n);
  std::vector<int> stack;
  for (int root = 0; root < n; ++root) {
    if (parent[root] != -1) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const int j = stack.back();
      if (head[j] != -1) {
        const int child = head[j];
        head[j] = sibling[child];
        stack.push_back(child);
      } else {
        stack.pop_back();
        order.push_back(j);
      }
    }
  }
  return order;
}

// Exchanges rows and columns x and y of a front whose fully summed columns are stored whole.
void swap_symmetric(double* panel, int* index, int* flags, int nf, int nfs, int x, int y) {
  if (x == y) return;
  std::swap(flags[x], flags[y]);
  const long cx = static_cast<long>(x) * nf, cy = static_cast<long>(y) * nf;
  std::swap_ranges(panel + cx, panel + cx + nf, panel + cy);
  for (int j = 0; j < nfs; ++j) {
    std::swap(panel[static_cast<long>(j) * nf + x], panel[static_cast<long>(j) * nf + y]);
  }
  std::swap(index[x], index[y]);
}

std::vector<int> amd(int n, const int* start, const int* index) {
  std::vector<int> order(n);
  double control[AMD_CONTROL];
  double info[AMD_INFO];
  amd_defaults(control);
  const int status = amd_order(n, start, index, order.data(), control, info);
  if (status != AMD_OK && status != AMD_OK_BUT_JUMBLED) {
    throw std::runtime_error("SparseLdlt: AMD ordering failed with status " +
                             std::to_string(status));
  }
  return order;
}

// max |x[i]|, in four independent lanes (max is exact in any order, so this vectorises).
DCOL_ALWAYS_INLINE inline double largest_magnitude(const double* x, int n) {
  double m[4] = {0.0, 0.0, 0.0, 0.0};
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    for (int lane = 0; lane < 4; ++lane) m[lane] = std::max(m[lane], std::abs(x[i + lane]));
  }
  for (; i < n; ++i) m[0] = std::max(m[0], std::abs(x[i]));
  return std::max(std::max(m[0], m[1]), std::max(m[2], m[3]));
}

// A pivot candidate's stability: |pivot| over the growth it allows (>= u to accept), and the 2x2
// block's second column, or -1 for a 1x1 pivot.
struct PivotCandidate {
  double ratio = 0.0;
  int partner = -1;
};

// The 1x1 pivot at cand of a front's uneliminated columns k.. (rows nf, fully summed nfs), and if
// that fails the 2x2 one with cand's largest fully summed entry.
DCOL_ALWAYS_INLINE inline PivotCandidate evaluate_pivot(const double* panel, int nf, int nfs, int k,
                                                        int cand, double u, double tiny) {
  const int nr = nf - nfs;
  auto column = [&](int j) { return panel + static_cast<long>(j) * nf; };
  const double* c = column(cand);
  const double diagonal = std::abs(c[cand]);
  double largest_summed = 0.0;
  int other = -1;
  for (int i = k; i < nfs; ++i) {
    const double v = std::abs(c[i]);
    if (i != cand && v > largest_summed) {
      largest_summed = v;
      other = i;
    }
  }
  const double below = largest_magnitude(c + nfs, nr);  // the largest entry in the rows below
  const double gamma = std::max(largest_summed, below);
  PivotCandidate best;
  if (diagonal > tiny) {
    best.ratio = gamma > 0.0 ? diagonal / gamma : 1e300;
    if (best.ratio >= u) return best;
  }
  if (other == -1) return best;
  const double* o = column(other);
  double gamma_c = below, gamma_o = largest_magnitude(o + nfs, nr);
  for (int i = k; i < nfs; ++i) {
    if (i == cand || i == other) continue;
    gamma_c = std::max(gamma_c, std::abs(c[i]));
    gamma_o = std::max(gamma_o, std::abs(o[i]));
  }
  const double a = c[cand], b = c[other], d = o[other];
  const double det = a * d - b * b;
  // Not singular: no cancellation in det, and the block's smaller eigenvalue (at least
  // |det| / (its largest row sum)) above the tolerance, as a 1x1 pivot's magnitude must be.
  if (!(std::abs(det) > tiny * (std::abs(a * d) + b * b)) ||
      !(std::abs(det) > tiny * std::max(std::abs(a) + std::abs(b), std::abs(b) + std::abs(d)))) {
    return best;
  }
  const double growth = std::max(std::abs(d) * gamma_c + std::abs(b) * gamma_o,
                                 std::abs(b) * gamma_c + std::abs(a) * gamma_o);
  const double ratio = growth > 0.0 ? std::abs(det) / growth : 1e300;
  if (ratio > best.ratio) best = {ratio, other};
  return best;
}

// C -= A Wᵀ on the lower triangle of the n x n matrix C, where A and W are n x k, all by columns.
// dcol's own kernel rather than the BLAS: two factorisations run at once when one is made ahead,
// and a BLAS need not be safe for that (Debian's serial OpenBLAS is not). Blocks of 8 rows by 4
// columns are summed in registers, each over the whole k, then subtracted; the blocks on the
// diagonal also update the entries just above it, which nothing reads.
DCOL_VECTOR_CLONES void lower_rank_update(int n, int k, const double* a, int lda, const double* w,
                                          int ldw, double* c, int ldc) {
  constexpr int kRows = 8;
  constexpr int kColumns = 4;
  auto entry = [&](int i, int j) {
    double sum = 0.0;
    for (int p = 0; p < k; ++p)
      sum += a[static_cast<long>(p) * lda + i] * w[static_cast<long>(p) * ldw + j];
    c[static_cast<long>(j) * ldc + i] -= sum;
  };
  int j0 = 0;
  for (; j0 + kColumns <= n; j0 += kColumns) {
    int i0 = j0;
    for (; i0 + kRows <= n; i0 += kRows) {
      double sum[kColumns][kRows] = {};
      for (int p = 0; p < k; ++p) {
        const double* ap = a + static_cast<long>(p) * lda + i0;
        const double* wp = w + static_cast<long>(p) * ldw + j0;
        for (int jj = 0; jj < kColumns; ++jj) {
          for (int ii = 0; ii < kRows; ++ii) sum[jj][ii] += ap[ii] * wp[jj];
        }
      }
      for (int jj = 0; jj < kColumns; ++jj) {
        double* cj = c + static_cast<long>(j0 + jj) * ldc + i0;
        for (int ii = 0; ii < kRows; ++ii) cj[ii] -= sum[jj][ii];
      }
    }
    for (int j = j0; j < j0 + kColumns; ++j) {
      for (int i = std::max(i0, j); i < n; ++i) entry(i, j);
    }
  }
  for (int j = j0; j < n; ++j) {
    for (int i = j; i < n; ++i) entry(i, j);
  }
}

}  // namespace

void SparseLdlt::analyse(int n, const int* start, const int* index) {
  if (n <= 0) throw std::invalid_argument("SparseLdlt: the matrix must have at least one row");
  n_ = n;
  analysed_ = false;
  factorised_ = false;
  const int nnz = start[n];
  const int no_entries = 0;
  if (nnz == 0) index = &no_entries;  // AMD wants an array even when it is empty
  input_start_.assign(start, start + n + 1);
  entry_row_.resize(nnz);
  entry_column_.resize(nnz);
  for (int i = 0; i < n; ++i) {
    for (int k = start[i]; k < start[i + 1]; ++k) {
      if (index[k] < 0 || index[k] >= n) {
        throw std::invalid_argument("SparseLdlt: index " + std::to_string(index[k]) +
                                    " out of range in row " + std::to_string(i));
      }
      entry_row_[k] = i;
      entry_column_[k] = index[k];
    }
  }

  const std::vector<int> amd_order_result = amd(n, start, index);

  // Postorder AMD's elimination tree so that supernodes are contiguous and children precede
  // their parent (the contribution blocks then form a stack).
  std::vector<int> inverse(n);
  for (int k = 0; k < n; ++k) inverse[amd_order_result[k]] = k;
  permuted_lower(n, entry_row_, entry_column_, inverse, column_start_, column_row_, column_value_);
  const std::vector<int> amd_parent = elimination_tree(n, column_start_, column_row_);
  const std::vector<int> post = postorder(n, amd_parent);
  order_.resize(n);
  for (int k = 0; k < n; ++k) order_[k] = amd_order_result[post[k]];
  for (int k = 0; k < n; ++k) inverse[order_[k]] = k;
  permuted_lower(n, entry_row_, entry_column_, inverse, column_start_, column_row_, column_value_);
  // A postorder is an equivalent order: the tree stays the same, relabelled.
  std::vector<int> position_in_post(n), parent(n);
  for (int k = 0; k < n; ++k) position_in_post[post[k]] = k;
  for (int k = 0; k < n; ++k) {
    const int up = amd_parent[post[k]];
    parent[k] = up == -1 ? -1 : position_in_post[up];
  }

  // Column structures of L (rows below the diagonal): a column's own entries and its children's
  // structures without the children.
  std::vector<int> child_start(n + 1, 0), child_list(n);
  for (int j = 0; j < n; ++j) {
    if (parent[j] != -1) ++child_start[parent[j] + 1];
  }
  for (int j = 0; j < n; ++j) child_start[j + 1] += child_start[j];
  {
    std::vector<int> next(child_start.begin(), child_start.end() - 1);
    for (int j = 0; j < n; ++j) {
      if (parent[j] != -1) child_list[next[parent[j]]++] = j;
    }
  }
  std::vector<int> structure_start(n + 1, 0), structure;
  std::vector<int> mark(n, -1);
  for (int j = 0; j < n; ++j) {
    mark[j] = j;
    for (int k = column_start_[j]; k < column_start_[j + 1]; ++k) {
      const int r = column_row_[k];
      if (mark[r] != j) {
        mark[r] = j;
        structure.push_back(r);
      }
    }
    for (int c = child_start[j]; c < child_start[j + 1]; ++c) {
      const int child = child_list[c];
      for (int k = structure_start[child]; k < structure_start[child + 1]; ++k) {
        const int r = structure[k];
        if (mark[r] != j) {
          mark[r] = j;
          structure.push_back(r);
        }
      }
    }
    structure_start[j + 1] = static_cast<int>(structure.size());
  }

  // Fundamental supernodes: chains of single children whose structures nest.
  supernodes_.clear();
  row_indices_.clear();
  std::vector<int> supernode_of(n);
  for (int j = 0; j < n; ++j) {
    const int count = structure_start[j + 1] - structure_start[j];
    const bool extends = j > 0 && parent[j - 1] == j && child_start[j + 1] - child_start[j] == 1 &&
                         count == structure_start[j] - structure_start[j - 1] - 1;
    if (!extends) {
      Supernode node;
      node.first_column = j;
      supernodes_.push_back(node);
    }
    ++supernodes_.back().columns;
    supernode_of[j] = static_cast<int>(supernodes_.size()) - 1;
  }
  for (Supernode& node : supernodes_) {
    const int last = node.first_column + node.columns - 1;
    node.rows_offset = static_cast<int>(row_indices_.size());
    node.rows = structure_start[last + 1] - structure_start[last];
    row_indices_.insert(row_indices_.end(), structure.begin() + structure_start[last],
                        structure.begin() + structure_start[last + 1]);
    node.parent = parent[last] == -1 ? -1 : supernode_of[parent[last]];
  }
  amalgamate();
  for (const Supernode& node : supernodes_) {
    if (node.parent != -1) ++supernodes_[node.parent].children;
  }

  local_.assign(n, -1);
  scale_.assign(n, 1.0);
  values_.resize(nnz);
  work_.resize(n);
  fronts_.resize(supernodes_.size());
  analysed_ = true;
}

// Relaxed amalgamation: a supernode absorbs a child (or a child's child, once that child is
// absorbed) when the merged front stays small or gains few explicit zeros. The fronts of KKT
// systems are mostly single columns, where a front's fixed cost outweighs the flops on the zeros.
// The columns are then renumbered so that every merged supernode's are contiguous: an order
// that still eliminates children before parents has the same factor structure.
void SparseLdlt::amalgamate() {
  const int count = static_cast<int>(supernodes_.size());
  std::vector<std::vector<int>> children(count), members(count);
  for (int s = 0; s < count; ++s) {
    if (supernodes_[s].parent != -1) children[supernodes_[s].parent].push_back(s);
  }
  std::vector<int> columns(count);
  std::vector<double> entries(count);  // the nonzeros a supernode's columns would have alone
  auto triangle = [](double c) { return c * (c + 1.0) / 2.0; };
  for (int s = 0; s < count; ++s) {
    columns[s] = supernodes_[s].columns;
    entries[s] = triangle(columns[s]) + static_cast<double>(columns[s]) * supernodes_[s].rows;
  }
  std::vector<int> kept;
  for (int p = 0; p < count; ++p) {  // children before parents
    const double rows = supernodes_[p].rows;
    std::vector<int>& work = children[p];
    kept.clear();
    for (std::size_t i = 0; i < work.size(); ++i) {
      const int c = work[i];
      const int merged = columns[p] + columns[c];
      const double merged_entries = triangle(merged) + merged * rows;
      const double zeros = 1.0 - (entries[p] + entries[c]) / merged_entries;
      if (merged <= 8 || (merged <= 32 && zeros < 0.3) || zeros < 0.05) {
        columns[p] = merged;
        entries[p] += entries[c];
        // Before the members so far: c's absorbed children come later in the work list.
        members[p].insert(members[p].begin(), members[c].begin(), members[c].end());
        members[c].clear();
        work.insert(work.end(), children[c].begin(), children[c].end());
        children[c].clear();
      } else {
        kept.push_back(c);
      }
    }
    work = kept;
    members[p].push_back(p);
  }

  // The merged tree in postorder; each node's columns: its absorbed members', then its own.
  std::vector<int> column_order;
  column_order.reserve(n_);
  std::vector<Supernode> merged_nodes;
  std::vector<int> new_id(count, -1);
  std::vector<std::pair<int, std::size_t>> stack;
  for (int root = 0; root < count; ++root) {
    if (supernodes_[root].parent != -1) continue;
    stack.emplace_back(root, 0);
    while (!stack.empty()) {
      auto& [p, next] = stack.back();
      if (next < children[p].size()) {
        const int c = children[p][next++];
        stack.emplace_back(c, 0);
        continue;
      }
      Supernode node;
      node.first_column = static_cast<int>(column_order.size());
      node.columns = columns[p];
      node.rows_offset = supernodes_[p].rows_offset;
      node.rows = supernodes_[p].rows;
      node.parent = supernodes_[p].parent;  // an old id, mapped below
      for (const int m : members[p]) {
        for (int j = 0; j < supernodes_[m].columns; ++j) {
          column_order.push_back(supernodes_[m].first_column + j);
        }
      }
      for (const int m : members[p]) new_id[m] = static_cast<int>(merged_nodes.size());
      merged_nodes.push_back(node);
      stack.pop_back();
    }
  }
  std::vector<int> position(n_);
  for (int k = 0; k < n_; ++k) position[column_order[k]] = k;
  for (Supernode& node : merged_nodes) {
    if (node.parent != -1) node.parent = new_id[node.parent];
  }
  for (int& r : row_indices_) r = position[r];
  std::vector<int> order(n_);
  for (int k = 0; k < n_; ++k) order[k] = order_[column_order[k]];
  order_ = std::move(order);
  std::vector<int> inverse(n_);
  for (int k = 0; k < n_; ++k) inverse[order_[k]] = k;
  permuted_lower(n_, entry_row_, entry_column_, inverse, column_start_, column_row_, column_value_);
  supernodes_ = std::move(merged_nodes);
}

DCOL_VECTOR_CLONES SparseLdlt::Status SparseLdlt::factorise(const double* values) {
  factorised_ = false;
  if (!analysed_) return Status::kNotAnalysed;
  const int nnz = static_cast<int>(entry_column_.size());
  bool finite = true;
  for (int k = 0; k < nnz; ++k) finite &= std::isfinite(values[k]);
  if (!finite) return Status::kInvalidValues;
  const int* start = input_start_.data();
  const int* column = entry_column_.data();
  double* scale = scale_.data();
  double* largest = work_.data();
  std::fill(scale, scale + n_, 1.0);
  for (int pass = 0; pass < options_.scaling_passes; ++pass) {
    std::fill(largest, largest + n_, 0.0);
    for (int i = 0; i < n_; ++i) {
      const double si = scale[i];
      double row_largest = largest[i];
      for (int k = start[i]; k < start[i + 1]; ++k) {
        const int c = column[k];
        const double v = std::abs(values[k]) * si * scale[c];
        row_largest = std::max(row_largest, v);
        largest[c] = std::max(largest[c], v);
      }
      largest[i] = std::max(largest[i], row_largest);
    }
    for (int i = 0; i < n_; ++i) {
      if (largest[i] > 0.0) scale[i] /= std::sqrt(largest[i]);
    }
  }
  for (int i = 0; i < n_; ++i) {
    const double si = scale[i];
    for (int k = start[i]; k < start[i + 1]; ++k) values_[k] = values[k] * si * scale[column[k]];
  }

  positive_ = negative_ = delayed_ = two_by_two_ = 0;
  factor_.clear();
  front_index_.clear();
  pivots_.clear();
  stack_.clear();
  stack_values_.clear();
  stack_index_.clear();
  for (int s = 0; s < static_cast<int>(supernodes_.size()); ++s) {
    const Status status = factor_front(s, supernodes_[s].parent == -1);
    if (status != Status::kSuccess) return status;
  }
  factorised_ = true;
  return Status::kSuccess;
}

DCOL_VECTOR_CLONES SparseLdlt::Status SparseLdlt::factor_front(int s, bool root) {
  const Supernode& node = supernodes_[s];
  const int first_child = static_cast<int>(stack_.size()) - node.children;
  int delayed_in = 0;
  for (int c = first_child; c < static_cast<int>(stack_.size()); ++c) {
    delayed_in += stack_[c].delayed;
  }
  const int nfs = delayed_in + node.columns;
  const int nr = node.rows;
  const int nf = nfs + nr;

  Front& front = fronts_[s];
  front.size = nf;
  if (static_cast<int>(front_work_.size()) < nf) front_work_.resize(nf);
  front.index_offset = static_cast<int>(front_index_.size());
  for (int c = first_child; c < static_cast<int>(stack_.size()); ++c) {
    const int* delayed = stack_index_.data() + stack_[c].index_offset;
    front_index_.insert(front_index_.end(), delayed, delayed + stack_[c].delayed);
  }
  for (int j = 0; j < node.columns; ++j) front_index_.push_back(node.first_column + j);
  front_index_.insert(front_index_.end(), row_indices_.begin() + node.rows_offset,
                      row_indices_.begin() + node.rows_offset + nr);
  int* index = front_index_.data() + front.index_offset;
  for (int p = 0; p < nf; ++p) local_[index[p]] = p;

  // The front, nf x nf by columns, assembled into its lower triangle (in front order); the fully
  // summed columns are then completed to whole columns for the pivot search.
  front_.assign(static_cast<size_t>(nf) * nf, 0.0);
  double* f = front_.data();
  auto add = [f, nf](int la, int lb, double v) {
    f[static_cast<long>(std::min(la, lb)) * nf + std::max(la, lb)] += v;
  };
  for (int j = node.first_column; j < node.first_column + node.columns; ++j) {
    const int lj = local_[j];
    for (int k = column_start_[j]; k < column_start_[j + 1]; ++k) {
      add(local_[column_row_[k]], lj, values_[column_value_[k]]);
    }
  }
  for (int c = first_child; c < static_cast<int>(stack_.size()); ++c) {
    const Contribution& child = stack_[c];
    const int* rows = stack_index_.data() + child.index_offset;
    const double* v = stack_values_.data() + child.values_offset;
    child_map_.resize(child.size);
    for (int a = 0; a < child.size; ++a) child_map_[a] = local_[rows[a]];
    for (int b = 0; b < child.size; ++b) {
      const int lb = child_map_[b];
      for (int a = b; a < child.size; ++a) add(child_map_[a], lb, *v++);
    }
  }
  if (first_child < static_cast<int>(stack_.size())) {
    stack_values_.resize(stack_[first_child].values_offset);
    stack_index_.resize(stack_[first_child].index_offset);
    stack_.resize(first_child);
  }
  for (int p = 0; p < nf; ++p) local_[index[p]] = -1;
  for (int j = 1; j < nfs; ++j) {
    for (int i = 0; i < j; ++i) f[static_cast<long>(j) * nf + i] = f[static_cast<long>(i) * nf + j];
  }

  front.pivot_offset = static_cast<int>(pivots_.size());
  // Each pivot writes its columns whole before the Schur update reads them: no zeroing.
  weighted_.resize(static_cast<size_t>(nr) * nfs);
  int eliminated = eliminate(f, index, nf, nfs, 0, false);
  if (root && eliminated < nfs) eliminated = eliminate(f, index, nf, nfs, eliminated, true);
  if (root && eliminated < nfs) return Status::kSingular;
  front.eliminated = eliminated;
  delayed_ += nfs - eliminated;

  // The update of the rows below: C -= L_R (L_R D)ᵀ, its lower triangle (the upper is not used).
  if (nr > 0 && eliminated > 0) {
    lower_rank_update(nr, eliminated, f + nfs, nf, weighted_.data(), nr,
                      f + static_cast<long>(nfs) * nf + nfs, nf);
  }

  front.values_offset = static_cast<long>(factor_.size());
  factor_.insert(factor_.end(), f, f + static_cast<long>(nf) * eliminated);

  if (node.parent != -1) {
    Contribution out;
    out.size = nf - eliminated;
    out.delayed = nfs - eliminated;
    out.values_offset = static_cast<long>(stack_values_.size());
    out.index_offset = static_cast<int>(stack_index_.size());
    stack_index_.insert(stack_index_.end(), index + eliminated, index + nf);
    stack_values_.resize(stack_values_.size() + static_cast<size_t>(out.size) * (out.size + 1) / 2);
    double* packed = stack_values_.data() + out.values_offset;
    for (int b = eliminated; b < nf; ++b) {
      const double* column = f + static_cast<long>(b) * nf;
      packed = std::copy(column + b, column + nf, packed);
    }
    stack_.push_back(out);
  }
  return Status::kSuccess;
}

DCOL_VECTOR_CLONES int SparseLdlt::eliminate(double* panel, int* index, int nf, int nfs, int k,
                                             bool force) {
  const double u = options_.pivot_threshold;
  const double tiny = options_.singular_tolerance;
  const int nr = nf - nfs;
  auto column = [&](int j) { return panel + static_cast<long>(j) * nf; };
  if (k == 0) failed_at_.assign(nfs, -1);
  for (int step = 0; k < nfs; ++step) {
    // The first candidate that passes the threshold test is taken, trying first those that have
    // not failed before in this front (a constraint column whose partner variables are still
    // outside the front fails until the front ends). When forced (a root, where nothing can be
    // delayed), the most stable one is.
    int pivot = -1, partner = -1;
    if (!force) {
      for (int pass = 0; pass < 2 && pivot == -1; ++pass) {
        for (int cand = k; cand < nfs; ++cand) {
          const int failed = failed_at_[cand];
          if (pass == 0 ? failed != -1 : (failed == -1 || failed == step)) continue;
          const PivotCandidate c = evaluate_pivot(panel, nf, nfs, k, cand, u, tiny);
          if (c.ratio >= u) {
            pivot = cand;
            partner = c.partner;
            break;
          }
          failed_at_[cand] = step;
        }
      }
    } else {
      double best_ratio = 0.0;
      for (int cand = k; cand < nfs; ++cand) {
        const PivotCandidate c = evaluate_pivot(panel, nf, nfs, k, cand, u, tiny);
        if (c.ratio > best_ratio) {
          best_ratio = c.ratio;
          pivot = cand;
          partner = c.partner;
        }
      }
    }
    if (pivot == -1) return k;

    swap_symmetric(panel, index, failed_at_.data(), nf, nfs, k, pivot);
    if (partner != -1) {
      if (partner == k) partner = pivot;
      swap_symmetric(panel, index, failed_at_.data(), nf, nfs, k + 1, partner);
    }
    double* c0 = column(k);
    if (partner == -1) {
      const double d = c0[k];
      const double inverse = 1.0 / d;
      for (int j = k + 1; j < nfs; ++j) {
        const double f = c0[j] * inverse;
        if (f == 0.0) continue;
        double* cj = column(j);
        for (int i = k + 1; i < nf; ++i) cj[i] -= c0[i] * f;
      }
      std::copy(c0 + nfs, c0 + nf, weighted_.begin() + static_cast<long>(k) * nr);
      for (int i = k + 1; i < nf; ++i) c0[i] *= inverse;
      pivots_.push_back({d, 0.0, 0.0, 1});
      (d > 0.0 ? positive_ : negative_) += 1;
      k += 1;
    } else {
      double* c1 = column(k + 1);
      const double a = c0[k], b = c0[k + 1], d = c1[k + 1];
      const double det = a * d - b * b;
      for (int j = k + 2; j < nfs; ++j) {
        const double l0 = (c0[j] * d - c1[j] * b) / det;
        const double l1 = (c1[j] * a - c0[j] * b) / det;
        double* cj = column(j);
        for (int i = k + 2; i < nf; ++i) cj[i] -= c0[i] * l0 + c1[i] * l1;
      }
      std::copy(c0 + nfs, c0 + nf, weighted_.begin() + static_cast<long>(k) * nr);
      std::copy(c1 + nfs, c1 + nf, weighted_.begin() + static_cast<long>(k + 1) * nr);
      for (int i = k + 2; i < nf; ++i) {
        const double x0 = c0[i], x1 = c1[i];
        c0[i] = (x0 * d - x1 * b) / det;
        c1[i] = (x1 * a - x0 * b) / det;
      }
      c0[k + 1] = 0.0;
      pivots_.push_back({a, b, d, 2});
      pivots_.push_back({0.0, 0.0, 0.0, 0});
      if (det < 0.0) {
        ++positive_;
        ++negative_;
      } else {
        (a > 0.0 ? positive_ : negative_) += 2;
      }
      ++two_by_two_;
      k += 2;
    }
  }
  return k;
}

DCOL_VECTOR_CLONES void SparseLdlt::solve(double* rhs) const {
  if (!factorised_) throw std::logic_error("SparseLdlt::solve: no successful factorise()");
  double* w = work_.data();
  for (int k = 0; k < n_; ++k) w[k] = scale_[order_[k]] * rhs[order_[k]];
  // Each front works on its rows gathered into y, contiguous.
  double* y = front_work_.data();
  const int fronts = static_cast<int>(fronts_.size());
  // Gathers front s's rows of w into y.
  auto gather = [&](int s, const int*& index, const double*& l, const Pivot*& piv) -> const Front& {
    const Front& f = fronts_[s];
    index = front_index_.data() + f.index_offset;
    l = factor_.data() + f.values_offset;
    piv = pivots_.data() + f.pivot_offset;
    for (int i = 0; i < f.size; ++i) y[i] = w[index[i]];
    return f;
  };
  const int* index = nullptr;
  const double* l = nullptr;
  const Pivot* piv = nullptr;
  for (int s = 0; s < fronts; ++s) {
    const Front& f = gather(s, index, l, piv);
    const int nf = f.size;
    for (int k = 0; k < f.eliminated; ++k) {
      const double* c0 = l + static_cast<long>(k) * nf;
      if (piv[k].size == 1) {
        const double y0 = y[k];
        for (int i = k + 1; i < nf; ++i) y[i] -= c0[i] * y0;
      } else {
        const double* c1 = c0 + nf;
        const double y0 = y[k], y1 = y[k + 1];
        for (int i = k + 2; i < nf; ++i) y[i] -= c0[i] * y0 + c1[i] * y1;
        ++k;
      }
    }
    for (int k = 0; k < f.eliminated; ++k) {
      if (piv[k].size == 1) {
        y[k] /= piv[k].d;
      } else {
        const double a = piv[k].d, b = piv[k].offdiagonal, d = piv[k].second;
        const double det = a * d - b * b;
        const double y0 = y[k], y1 = y[k + 1];
        y[k] = (y0 * d - y1 * b) / det;
        y[k + 1] = (y1 * a - y0 * b) / det;
        ++k;
      }
    }
    for (int i = 0; i < nf; ++i) w[index[i]] = y[i];
  }
  for (int s = fronts - 1; s >= 0; --s) {
    const Front& f = gather(s, index, l, piv);
    const int nf = f.size;
    for (int k = f.eliminated - 1; k >= 0; --k) {
      if (piv[k].size == 0) {
        const double* c0 = l + static_cast<long>(k - 1) * nf;
        const double* c1 = c0 + nf;
        double s0 = 0.0, s1 = 0.0;
        for (int i = k + 1; i < nf; ++i) {
          s0 += c0[i] * y[i];
          s1 += c1[i] * y[i];
        }
        y[k - 1] -= s0;
        y[k] -= s1;
        --k;
      } else {
        const double* c0 = l + static_cast<long>(k) * nf;
        double s0 = 0.0;
        for (int i = k + 1; i < nf; ++i) s0 += c0[i] * y[i];
        y[k] -= s0;
      }
    }
    for (int k = 0; k < f.eliminated; ++k) w[index[k]] = y[k];
  }
  for (int k = 0; k < n_; ++k) rhs[order_[k]] = scale_[order_[k]] * w[k];
}

long SparseLdlt::factor_entries() const {
  long entries = 0;
  for (const Front& f : fronts_) {
    entries += static_cast<long>(f.size) * f.eliminated -
               static_cast<long>(f.eliminated) * (f.eliminated - 1) / 2;
  }
  return entries;
}

}  // namespace dcol::linalg
