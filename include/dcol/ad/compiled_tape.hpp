// Compiled tapes: a tape program's forward and Hessian sweeps (tape_program.hpp) written out as
// straight-line C++ for one plan and row width, compiled with the program that uses it.
//
// The interpreter reads every node, its operands and its chunk range from memory and loops over
// a variable number of chunks; the compiled sweeps have all of that as constants, so each row is
// a few vector instructions. They compute exactly what the interpreter computes (the same
// operations in the same order), bit for bit, when the file is built as dcol is: with
// -ffp-contract=off (CMake: link dcol_floating_point), so that no variant fuses multiply-adds.
// Constants the compiler could fold into a different rounding (pow's exponent, its base) are read
// through unfolded(), so they are applied at run time as in the interpreter.
//
// make_ad_function looks a compiled tape up by the program's fingerprint and the sweeps' format
// when it records a tape, and uses it when one is registered; otherwise it interprets. So a
// compiled tape that no longer matches its model (other parameters, a changed model) or the
// interpreter (kCompiledTapeFormat) is never used: it is only not faster.
// To compile a function's tape: write compiled_tape_source(...) (VectorFunction::tape_source) to
// a .cpp file and build it into the program; its static registration does the rest.
#pragma once

#include <cstdint>
#include <string>

#include "dcol/ad/tape_program.hpp"

namespace dcol::ad {

// The version of what the compiled sweeps compute: to be raised whenever TapeProgram's sweeps
// change their operations or their order, so that files written before are no longer used.
constexpr int kCompiledTapeFormat = 1;

struct CompiledTape {
  std::uint64_t fingerprint = 0;
  int format = 0;  // kCompiledTapeFormat when written
  int width = 0;   // doubles per tangent row
  int nodes = 0;
  // Doubles of the packed rows: the chunks of the tangent rows the reverse sweep reads (those of
  // the operands of nonlinear nodes), one after the other. A point's values and packed rows are
  // all its Hessian needs, a fraction of its tangents (the shuttle: 925 values and 1 384 packed
  // doubles against 14 800 doubles of tangents).
  int packed = 0;
  // TapeProgram::forward<width> with the plan: values v and tangents t (guards not checked), and
  // the packed rows.
  void (*forward)(const double* z, double* v, double* t, double* packed) = nullptr;
  // TapeProgram::hessian<width> with the plan, from the values and the packed rows.
  void (*hessian)(const double* v, const double* packed, const double* weights, double* abar,
                  double* half) = nullptr;
};

// Makes a compiled tape known; a generated file does so from a static CompiledTapeRegistration.
void register_compiled_tape(const CompiledTape& tape);

// The registered compiled tape of this fingerprint, width and size in the current format, or
// nullptr.
const CompiledTape* find_compiled_tape(std::uint64_t fingerprint, int width, int nodes);

// Returns c, out of the compiler's sight (defined in the library): a compiled sweep's constant
// that must not be folded at compile time.
double unfolded(double c);

struct CompiledTapeRegistration {
  explicit CompiledTapeRegistration(const CompiledTape& tape) { register_compiled_tape(tape); }
};

// C++ source of the sweeps of `program` with `plan` and rows of `width` doubles, registering
// itself under the program's fingerprint. `name` goes into the file's comment only.
std::string compiled_tape_source(const TapeProgram& program, const TapePlan& plan, int width,
                                 const std::string& name);

}  // namespace dcol::ad
