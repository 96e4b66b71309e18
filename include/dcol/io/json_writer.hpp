// A small streaming JSON writer: objects, arrays, numbers (non-finite ones as null), strings
// with escapes, booleans. Keys and values are written in call order; nesting is checked.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "dcol/core/types.hpp"

namespace dcol::io {

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(const std::string& name);
  JsonWriter& value(double v);
  JsonWriter& value(int v);
  JsonWriter& value(bool v);
  JsonWriter& value(const std::string& v);
  JsonWriter& value(const char* v) { return value(std::string(v)); }
  JsonWriter& value(const VectorXd& v);
  JsonWriter& value(const std::vector<std::string>& v);
  // Rows of a matrix as an array of arrays.
  JsonWriter& rows(const MatrixXd& m);
  template <class T>
  JsonWriter& field(const std::string& name, const T& v) {
    key(name);
    return value(v);
  }

 private:
  void separate();
  void indent();
  std::ostream& out_;
  std::vector<bool> first_;  // per open container: nothing written yet
  bool after_key_ = false;
};

std::string json_escape(const std::string& s);

}  // namespace dcol::io
