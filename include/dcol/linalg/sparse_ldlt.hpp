#pragma once

#include <vector>

namespace dcol::linalg {

// Sparse symmetric indefinite factorisation P S A S Pᵀ = L D Lᵀ for the KKT systems of an
// interior-point method: a fill-reducing ordering (AMD), symmetric scaling S (Ruiz
// equilibration), and a multifrontal factorisation whose fronts pivot by threshold 1x1 and 2x2
// Bunch-Kaufman-style tests; a pivot a front cannot accept is delayed to its parent. D's
// inertia is reported, as the interior-point method's inertia correction needs it.
//
// Fronts of direct-collocation KKT systems are small (tens of rows), where a general solver's
// per-front overhead dominates its flops; this one keeps one buffer set across factorisations.
class SparseLdlt {
 public:
  struct Options {
    double pivot_threshold = 1e-4;      // u: accept a pivot when |pivot| >= u * largest below it
    double singular_tolerance = 1e-10;  // after scaling: a pivot below it means singular
    int scaling_passes = 3;             // Ruiz equilibration passes (0: no scaling)
  };
  // kInvalidValues: a NaN or an infinity among the values.
  enum class Status { kSuccess, kSingular, kInvalidValues, kNotAnalysed };

  SparseLdlt() = default;
  explicit SparseLdlt(const Options& options) : options_(options) {}

  // The pattern of one triangle (either), compressed by rows or columns, 0-based: the entries of
  // row (column) i are index[start[i]] .. index[start[i + 1] - 1]. An off-diagonal entry appears
  // once. factorise() takes the values in the same order.
  void analyse(int n, const int* start, const int* index);
  Status factorise(const double* values);
  // Solves A x = b in place; throws std::logic_error unless the last factorise() succeeded.
  void solve(double* rhs) const;

  int size() const { return n_; }
  int positive_eigenvalues() const { return positive_; }
  int negative_eigenvalues() const { return negative_; }
  int delayed_pivots() const { return delayed_; }
  int two_by_two_pivots() const { return two_by_two_; }
  long factor_entries() const;

 private:
  struct Supernode {
    int first_column = 0;  // own columns first_column .. first_column + columns - 1
    int columns = 0;
    int rows_offset = 0;  // row_indices_[rows_offset ..]: the rows below the own columns
    int rows = 0;
    int parent = -1;  // -1 at a root
    int children = 0;
  };
  struct Front {             // the factor of one supernode, set by factorise()
    int size = 0;            // rows of the front
    int eliminated = 0;      // pivots taken here
    long values_offset = 0;  // L: size x eliminated, column-major
    int index_offset = 0;    // front_index_: the front's rows (elimination-order indices)
    int pivot_offset = 0;    // pivots_: one per eliminated column
  };
  struct Pivot {
    double d = 0.0;            // 1x1: the pivot; 2x2: the block's first diagonal entry
    double offdiagonal = 0.0;  // 2x2, on the block's first column: the off-diagonal entry
    double second = 0.0;       // 2x2, on the block's first column: the second diagonal entry
    int size = 1;              // 1, 2 (first column of a 2x2 block) or 0 (its second column)
  };
  struct Contribution {  // a child's update matrix waiting on the stack for its parent
    int size = 0;
    int delayed = 0;         // its first indices are pivots the child could not take
    long values_offset = 0;  // packed lower triangle, by columns
    int index_offset = 0;
  };

  void amalgamate();
  Status factor_front(int s, bool root);
  int eliminate(double* panel, int* index, int nf, int nfs, int k, bool force);

  Options options_;
  int n_ = 0;
  bool analysed_ = false;
  bool factorised_ = false;
  std::vector<int> order_;         // order_[k]: the original index eliminated k-th
  std::vector<int> column_start_;  // permuted lower triangle of A by columns
  std::vector<int> column_row_;
  std::vector<int> column_value_;  // index of each entry into factorise()'s values
  std::vector<int> input_start_, entry_row_, entry_column_;  // the input pattern
  std::vector<Supernode> supernodes_;
  std::vector<int> row_indices_;

  std::vector<double> scale_;   // by original index
  std::vector<double> values_;  // scaled values of the input entries
  std::vector<Front> fronts_;
  std::vector<double> factor_;
  std::vector<int> front_index_;
  std::vector<Pivot> pivots_;
  std::vector<Contribution> stack_;
  std::vector<double> stack_values_;
  std::vector<int> stack_index_;
  std::vector<int> local_;  // elimination-order index -> row in the current front
  std::vector<double> front_, weighted_;
  std::vector<int> child_map_;
  std::vector<int> failed_at_;  // per fully summed column: the pivot step it last failed
  mutable std::vector<double> work_, front_work_;
  int positive_ = 0, negative_ = 0, delayed_ = 0, two_by_two_ = 0;
};

}  // namespace dcol::linalg
