// Numbers as printf's "%.Ng" writes them, through std::to_chars (the same text, several times
// faster; results and trajectory tables hold tens of thousands of numbers).
#pragma once

#include <charconv>
#include <ostream>

namespace dcol::internal {

// digits <= 17 (every double's shortest exact text fits the buffer).
inline void write_general(std::ostream& out, double v, int digits) {
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, digits);
  out.write(buf, r.ptr - buf);
}

// The shortest text that reads back as v exactly; NaN as "nan" (its sign means nothing).
inline void write_shortest(std::ostream& out, double v) {
  if (v != v) {
    out << "nan";
    return;
  }
  char buf[40];
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general);
  out.write(buf, r.ptr - buf);
}

}  // namespace dcol::internal
