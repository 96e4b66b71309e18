#include "dcol/io/expression_function.hpp"

#include <atomic>
#include <cstdio>
#include <cstdlib>

namespace dcol::io {

namespace {

std::atomic<long> g_sequence{0};

std::string format_number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// The parts of the transcription's message "function 'NAME' returned V at output I (WHERE,
// inputs z0, z1, ...)".
struct Failure {
  std::string function;
  int output = 0;
  std::string where;
  VectorXd point;
};

std::optional<Failure> parse_failure(const std::string& message) {
  const std::string head = "function '";
  const std::size_t start = message.find(head);
  if (start == std::string::npos) return std::nullopt;
  const std::size_t name_end = message.find("' returned ", start + head.size());
  const std::size_t output_at = message.find(" at output ", name_end);
  const std::size_t open = message.find(" (", output_at);
  const std::size_t inputs_at = message.find(", inputs ", open);
  const std::size_t close = message.rfind(')');
  if (name_end == std::string::npos || output_at == std::string::npos ||
      open == std::string::npos || inputs_at == std::string::npos || close == std::string::npos ||
      close < inputs_at) {
    return std::nullopt;
  }
  Failure f;
  f.function = message.substr(start + head.size(), name_end - start - head.size());
  f.output = std::atoi(message.c_str() + output_at + 11);
  f.where = message.substr(open + 2, inputs_at - open - 2);
  std::vector<double> values;
  const char* p = message.c_str() + inputs_at + 9;
  const char* end = message.c_str() + close;
  while (p < end) {
    char* next = nullptr;
    const double v = std::strtod(p, &next);
    if (next == p) return std::nullopt;
    values.push_back(v);
    p = next;
    while (p < end && (*p == ',' || *p == ' ')) ++p;
  }
  f.point = Eigen::Map<const VectorXd>(values.data(), static_cast<Index>(values.size()));
  return f;
}

std::string explain(const ExpressionSource& source, const NonFiniteEvent& event,
                    const std::string& where_in_nlp) {
  const auto at = [&](const std::vector<std::string>& v) {
    return event.output >= 0 && event.output < static_cast<int>(v.size()) ? v[event.output]
                                                                          : std::string();
  };
  std::string text;
  const std::string where = at(source.where);
  if (!where.empty()) text += where + ": ";
  const std::string label = at(source.labels);
  text += label.empty() ? "function '" + source.function + "'" : label;
  text += event.derivative_only ? " has a non-finite derivative" : " is not finite";
  if (!where_in_nlp.empty()) text += " (" + where_in_nlp + ")";
  std::string point;
  for (Index i = 0; i < event.point.size(); ++i) {
    const std::string name =
        i < static_cast<Index>(source.input_names.size()) && !source.input_names[i].empty()
            ? source.input_names[i]
            : "input " + std::to_string(i);
    point += (i ? ", " : "") + name + " = " + format_number(event.point[i]);
  }
  text += " at (" + point + ")";
  if (event.derivative_only) {
    return text +
           "; its value is finite, so an operation's derivative is infinite there (sqrt "
           "at 0, or a power with a non-integer exponent of 0, say)";
  }
  const auto diagnosis = source.program.diagnose(event.point);
  if (diagnosis) {
    text += ": " + diagnosis->message();
    if (diagnosis->kind == ExpressionProgram::NonFinite::Kind::kDefinition) {
      for (const auto& [name, loc] : source.definition_where) {
        if (name == diagnosis->name) text += " (definition at " + loc + ")";
      }
    }
  }
  return text;
}

}  // namespace

void NonFiniteWatch::record(const double* z, int n, int output, bool derivative_only) {
  const long sequence = ++g_sequence;
  NonFiniteEvent e;
  e.sequence = sequence;
  e.output = output;
  e.derivative_only = derivative_only;
  e.point = Eigen::Map<const VectorXd>(z, n);
  const bool finite = e.point.allFinite();
  std::lock_guard<std::mutex> lock(mutex_);
  last_ = e;
  if (finite) last_finite_ = std::move(e);
}

NonFiniteEvent NonFiniteWatch::last() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_;
}

NonFiniteEvent NonFiniteWatch::last_at_finite_point() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return last_finite_;
}

std::optional<std::string> explain_non_finite(const std::vector<ExpressionSource>& sources,
                                              const std::string& failure) {
  if (const auto f = parse_failure(failure)) {
    for (const ExpressionSource& s : sources) {
      if (s.function != f->function || f->point.size() != s.program.num_inputs()) continue;
      NonFiniteEvent e;
      e.output = f->output;
      e.point = f->point;
      e.derivative_only = false;
      return explain(s, e, f->where);
    }
  }
  for (const bool finite : {true, false}) {
    const ExpressionSource* latest = nullptr;
    NonFiniteEvent event;
    for (const ExpressionSource& s : sources) {
      if (!s.watch) continue;
      const NonFiniteEvent e = finite ? s.watch->last_at_finite_point() : s.watch->last();
      if (e.sequence > event.sequence) {
        event = e;
        latest = &s;
      }
    }
    if (latest != nullptr) return explain(*latest, event, {});
  }
  return std::nullopt;
}

}  // namespace dcol::io
