// dcol check: validate, print the NLP's size, check the derivatives at the initial guess.
#include <cstdio>

#include "commands.hpp"
#include "dcol/core/error.hpp"
#include "dcol/solve.hpp"
#include "dcol/transcription/transcription.hpp"
#include "derivative_check.hpp"
#include "route.hpp"

namespace dcol::cli {

namespace {

std::string density(double nonzeros, double entries) {
  if (entries <= 0.0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g%%", 100.0 * nonzeros / entries);
  return buf;
}

const char* kind_name(DerivativeEntry::Kind k) {
  switch (k) {
    case DerivativeEntry::Kind::kGradient:
      return "gradient";
    case DerivativeEntry::Kind::kJacobian:
      return "Jacobian";
    case DerivativeEntry::Kind::kHessian:
      return "Hessian";
  }
  return "";
}

std::string describe_entry(const transcription::Transcription& nlp, const DerivativeEntry& e) {
  switch (e.kind) {
    case DerivativeEntry::Kind::kGradient:
      return "d objective / d " + nlp.describe_variable(e.col);
    case DerivativeEntry::Kind::kJacobian:
      return "d [" + nlp.describe_row(e.row) + "] / d " + nlp.describe_variable(e.col);
    case DerivativeEntry::Kind::kHessian:
      return "d2 L / d " + nlp.describe_variable(e.row) + " d " + nlp.describe_variable(e.col);
  }
  return "";
}

// Checks one stage's NLP at its initial point; prints the size and the worst entries.
bool check_stage(const io::ProblemFile& file, const io::StageFile& stage,
                 const ocp::Problem& problem, const solution::Solution* start,
                 const CheckArgs& args, std::ostream& out, std::ostream& err, bool& evaluated) {
  std::unique_ptr<transcription::Transcription> nlp;
  try {
    nlp = std::make_unique<transcription::Transcription>(problem, grids_for(problem, stage.solve));
  } catch (const InputError& e) {
    throw InputError(file.path + ": " + e.what());
  }
  const double n = nlp->num_variables(), m = nlp->num_constraints();
  const double jnz = static_cast<double>(nlp->jacobian_pattern().size());
  const double hnz = static_cast<double>(nlp->hessian_pattern().size());
  if (!args.verbosity.quiet) {
    out << "NLP: " << nlp->num_variables() << " variables, " << nlp->num_constraints()
        << " constraints\n"
        << "  Jacobian: " << static_cast<long>(jnz) << " nonzeros, density " << density(jnz, n * m)
        << "\n"
        << "  Hessian (lower triangle): " << static_cast<long>(hnz) << " nonzeros, density "
        << density(hnz, n * (n + 1) / 2) << "\n";
  }
  VectorXd x;
  try {
    x = start ? interpolate_start(*nlp, *start) : nlp->initial_point();
  } catch (const InputError& e) {
    throw InputError(file.path + ": " + e.what());
  }
  const DerivativeReport report = check_derivatives(*nlp, x, args.worst);
  evaluated = report.evaluated;
  if (!report.evaluated) {
    err << file.path << ": the NLP cannot be evaluated at the initial guess: " << report.failure
        << "\n";
    const auto why = io::explain_non_finite(stage.expressions, report.failure);
    if (why) err << "  " << *why << "\n";
    return false;
  }
  bool ok = true;
  if (!args.verbosity.quiet) {
    out << "derivatives at the initial guess against central differences ("
        << report.columns_checked << " of " << nlp->num_variables() << " columns";
    if (report.columns_skipped > 0) {
      out << "; " << report.columns_skipped << " skipped where a perturbed evaluation failed";
    }
    out << "):\n";
  }
  for (int k = 0; k < 3; ++k) {
    const auto kind = static_cast<DerivativeEntry::Kind>(k);
    const bool pass = report.max_error[k] <= args.threshold;
    ok = ok && pass;
    if (args.verbosity.quiet) continue;
    out << "  " << kind_name(kind) << ": largest error " << format_number(report.max_error[k], 3)
        << (pass ? "" : "  > threshold " + format_number(args.threshold, 3)) << "\n";
    for (const DerivativeEntry& e : report.worst[k]) {
      if (e.error == 0.0) continue;
      out << "    " << format_number(e.error, 3) << "  " << describe_entry(*nlp, e) << ": exact "
          << format_number(e.analytic, 10) << ", difference " << format_number(e.difference, 10)
          << (e.in_pattern ? "" : " (outside the pattern)") << "\n";
    }
  }
  return ok;
}

}  // namespace

int check_command(const CheckArgs& args, std::ostream& out, std::ostream& err) {
  io::ProblemFile file = io::load_problem_file(args.file);
  apply_overrides(args.overrides, file);
  check_solver_options(file);
  if (!args.verbosity.quiet) {
    out << args.file << ": valid problem file '" << file.name << "' ("
        << (file.builtin.empty() ? "expressions" : "built-in model " + file.builtin) << ")";
    if (file.continuation) out << ", " << file.stages.size() << " continuation stages";
    if (file.sweep) {
      out << ", a sweep of " << file.sweep->values.size() << " members over "
          << file.sweep->argument << " (checking the first)";
    }
    out << "\n";
  }
  bool ok = true;
  for (std::size_t i = 0; i < file.stages.size(); ++i) {
    const io::StageFile& stage = file.stages[i];
    ocp::Problem problem = stage.problem;
    const bool seeded = i == 0 && file.seed && !file.start;
    if (seeded) {
      try {
        apply_seed(problem, seed_guesses(stage));
      } catch (const InputError& e) {
        throw InputError(file.key_locations.at("seed").str() + ": " + e.what());
      }
    }
    if (!args.verbosity.quiet && file.continuation) {
      out << "stage '" << stage.name << "' ("
          << (stage.builtin.empty() ? "expressions" : "built-in model " + stage.builtin)
          << (seeded ? ", at the seed" : "") << "):\n";
    } else if (!args.verbosity.quiet && seeded) {
      out << "at the seed of model " << stage.builtin << ":\n";
    }
    if (!args.verbosity.quiet && args.verbosity.verbose) {
      for (int p = 0; p < problem.num_phases(); ++p) {
        const auto& g = stage.solve.grids[p];
        out << "  phase '" << problem.phase(p).name() << "': " << problem.phase(p).num_states()
            << " states, " << problem.phase(p).num_controls() << " controls, "
            << transcription::to_string(g.scheme) << " on " << g.mesh.intervals() << " intervals\n";
      }
    }
    bool evaluated = true;
    const solution::Solution* start = i == 0 && file.start ? &*file.start : nullptr;
    ok = check_stage(file, stage, problem, start, args, out, err, evaluated) && ok;
    if (!evaluated) return kNotSolved;
  }
  out << (ok ? "check passed" : "check FAILED: derivatives disagree with finite differences")
      << "\n";
  return ok ? kSolved : kNotSolved;
}

}  // namespace dcol::cli
