#include "dcol/io/json_writer.hpp"

#include <cmath>
#include <cstdio>

#include "../internal/general_format.hpp"
#include "dcol/core/error.hpp"

namespace dcol::io {

std::string json_escape(const std::string& s) {
  std::string r;
  r.reserve(s.size() + 2);
  for (const char c : s) {
    switch (c) {
      case '"':
        r += "\\\"";
        break;
      case '\\':
        r += "\\\\";
        break;
      case '\n':
        r += "\\n";
        break;
      case '\t':
        r += "\\t";
        break;
      case '\r':
        r += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          r += buf;
        } else {
          r += c;
        }
    }
  }
  return r;
}

void JsonWriter::indent() {
  out_ << '\n';
  for (std::size_t i = 0; i < first_.size(); ++i) out_ << "  ";
}

void JsonWriter::separate() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (first_.empty()) return;
  if (!first_.back()) out_ << ',';
  first_.back() = false;
  indent();
}

JsonWriter& JsonWriter::begin_object() {
  separate();
  out_ << '{';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_object() {
  if (first_.empty()) throw Error("JsonWriter: end_object without begin_object");
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) indent();
  out_ << '}';
  if (first_.empty()) out_ << '\n';
  return *this;
}

JsonWriter& JsonWriter::begin_array() {
  separate();
  out_ << '[';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::end_array() {
  if (first_.empty()) throw Error("JsonWriter: end_array without begin_array");
  const bool empty = first_.back();
  first_.pop_back();
  if (!empty) indent();
  out_ << ']';
  return *this;
}

JsonWriter& JsonWriter::key(const std::string& name) {
  separate();
  out_ << '"' << json_escape(name) << "\": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::value(double v) {
  separate();
  if (!std::isfinite(v)) {
    out_ << "null";
  } else {
    internal::write_general(out_, v, 17);
  }
  return *this;
}

JsonWriter& JsonWriter::value(int v) {
  separate();
  out_ << v;
  return *this;
}

JsonWriter& JsonWriter::value(bool v) {
  separate();
  out_ << (v ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::value(const std::string& v) {
  separate();
  out_ << '"' << json_escape(v) << '"';
  return *this;
}

// Numeric arrays stay on one line: results hold long ones.
JsonWriter& JsonWriter::value(const VectorXd& v) {
  separate();
  out_ << '[';
  for (Index i = 0; i < v.size(); ++i) {
    if (i) out_ << ", ";
    if (std::isfinite(v[i])) {
      internal::write_general(out_, v[i], 17);
    } else {
      out_ << "null";
    }
  }
  out_ << ']';
  return *this;
}

JsonWriter& JsonWriter::value(const std::vector<std::string>& v) {
  separate();
  out_ << '[';
  for (std::size_t i = 0; i < v.size(); ++i) {
    out_ << (i ? ", " : "") << '"' << json_escape(v[i]) << '"';
  }
  out_ << ']';
  return *this;
}

JsonWriter& JsonWriter::rows(const MatrixXd& m) {
  begin_array();
  for (Index r = 0; r < m.rows(); ++r) value(VectorXd(m.row(r).transpose()));
  return end_array();
}

}  // namespace dcol::io
