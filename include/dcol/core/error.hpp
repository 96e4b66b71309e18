// The exceptions dcol throws. Bad user input throws InputError; a NaN or Inf produced by a user
// function throws EvaluationError. Both carry a message that names where and what.
#pragma once

#include <stdexcept>
#include <string>

namespace dcol {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Malformed problem, wrong sizes, inconsistent bounds, unknown names or options.
class InputError : public Error {
 public:
  using Error::Error;
};

// A user function returned NaN or Inf; the message names the function, phase and point.
class EvaluationError : public Error {
 public:
  using Error::Error;
};

}  // namespace dcol
