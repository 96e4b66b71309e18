// The `dcol` command-line tool as a function: run(args, out, err) parses the arguments (without
// the program name), runs the command and returns the exit code, writing results and summaries
// to `out` and progress, notes and errors to `err`. The binary's main() is a call to it; tests
// call it in-process.
//
// Commands: solve FILE, check FILE, seed FILE, plot RESULT_DIR, simulate RESULT; `dcol COMMAND
// --help`.
// Exit codes: kSolved (0) solved / check passed / plots or simulation made; kNotSolved (1) not
// converged, infeasible, evaluation error, derivative check failed, plots or simulation failed;
// kBadInput (2) bad problem file, bad result file or usage. kInternalError (3) means a bug in
// dcol (an exception nothing expected), never the user's input.
#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace dcol::cli {

inline constexpr int kSolved = 0;
inline constexpr int kNotSolved = 1;
inline constexpr int kBadInput = 2;
inline constexpr int kInternalError = 3;

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

// The dcol executable that `dcol solve -j N` starts for a sweep's chunks (main() sets its own;
// callers of run() in-process may set it or $DCOL_EXECUTABLE).
void set_executable_path(std::string path);

}  // namespace dcol::cli
