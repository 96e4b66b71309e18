// An expression-built function that remembers where it last produced a non-finite value, so that
// a solve ending in an evaluation error can name the expression, the point and the first
// non-finite definition (ExpressionProgram::diagnose).
//
// WatchedProgram is the functor given to make_ad_function: it evaluates its ExpressionProgram and,
// when an output's value or derivative is NaN or Inf, copies the input point into its
// NonFiniteWatch (shared by every copy of the functor). Finite evaluations only pay a finiteness
// test of the outputs; recording allocates, which is fine on a path that already failed.
// Tracing (sparsity detection) and tape recording are never watched: they run at nominal points,
// not the solver's. The problem-file reader therefore keeps expressions on dual numbers, whose
// evaluations the watch sees.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "dcol/ad/dual.hpp"
#include "dcol/ad/dual2.hpp"
#include "dcol/ad/tape.hpp"
#include "dcol/ad/tracer.hpp"
#include "dcol/core/types.hpp"
#include "dcol/io/expression.hpp"

namespace dcol::io {

struct NonFiniteEvent {
  long sequence = 0;             // order among all watches of the process; 0: nothing recorded
  int output = 0;                // the first non-finite output
  bool derivative_only = false;  // the values were finite, a derivative was not
  VectorXd point;
};

class NonFiniteWatch {
 public:
  void record(const double* z, int n, int output, bool derivative_only);
  NonFiniteEvent last() const;
  // The last event whose input point was finite (a NaN input only passes on a NaN from
  // elsewhere).
  NonFiniteEvent last_at_finite_point() const;

 private:
  mutable std::mutex mutex_;
  NonFiniteEvent last_;
  NonFiniteEvent last_finite_;
};

namespace detail {

inline bool finite_value(double x) {
  return std::isfinite(x);
}
template <int N>
bool finite_value(const ad::Dual<N>& x) {
  return std::isfinite(x.v);
}
template <int N>
bool finite_value(const ad::Dual2<N>& x) {
  return std::isfinite(x.v);
}
inline bool all_finite(double x) {
  return std::isfinite(x);
}
template <int N>
bool all_finite(const ad::Dual<N>& x) {
  bool ok = std::isfinite(x.v);
  for (double d : x.d) ok = ok && std::isfinite(d);
  return ok;
}
template <int N>
bool all_finite(const ad::Dual2<N>& x) {
  bool ok = std::isfinite(x.v);
  for (double g : x.g) ok = ok && std::isfinite(g);
  for (double h : x.h) ok = ok && std::isfinite(h);
  return ok;
}
inline double plain_value(double x) {
  return x;
}
template <class T>
double plain_value(const T& x) {
  return x.v;
}

}  // namespace detail

class WatchedProgram {
 public:
  WatchedProgram(ExpressionProgram program, std::shared_ptr<NonFiniteWatch> watch)
      : program_(std::move(program)), watch_(std::move(watch)) {}

  template <class T>
  void operator()(const VecIn<T>& z, VecOut<T>& out) const {
    program_(z, out);
    if constexpr (!std::is_same_v<T, ad::Tracer> && !std::is_same_v<T, ad::TapeVar>) {
      for (Index i = 0; i < out.size(); ++i) {
        if (detail::all_finite(out[i])) continue;
        std::vector<double> point(static_cast<std::size_t>(z.size()));
        for (Index j = 0; j < z.size(); ++j) point[j] = detail::plain_value(z[j]);
        watch_->record(point.data(), static_cast<int>(z.size()), static_cast<int>(i),
                       detail::finite_value(out[i]));
        return;
      }
    }
  }

 private:
  ExpressionProgram program_;
  std::shared_ptr<NonFiniteWatch> watch_;
};

// What a problem file built from expressions, for messages: one entry per VectorFunction.
struct ExpressionSource {
  std::string function;                  // the VectorFunction's name
  std::vector<std::string> labels;       // per output, e.g. "phase 'slide' dynamics of 'v'"
  std::vector<std::string> where;        // per output, "file:line:column" of its expression
  std::vector<std::string> input_names;  // per input slot
  // "file:line:column" of each definition the program may name, by definition name.
  std::vector<std::pair<std::string, std::string>> definition_where;
  ExpressionProgram program;
  std::shared_ptr<NonFiniteWatch> watch;
};

// A non-finite evaluation among `sources`, explained in one line: where the expression is, which
// output, the point, and the first non-finite definition with its cause; nullopt when there is
// nothing to explain. When `failure` is the transcription's message ("function 'NAME' returned
// nan at output I (WHERE, inputs z0, z1, ...)") and names one of the sources, that point is
// explained; otherwise the most recent recorded event, preferring one at a finite point (a NaN
// input only says that the NaN came from elsewhere).
std::optional<std::string> explain_non_finite(const std::vector<ExpressionSource>& sources,
                                              const std::string& failure = {});

}  // namespace dcol::io
