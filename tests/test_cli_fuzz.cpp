// Fuzzing the CLI with mutated versions of the shipped problem files: byte flips, deleted and
// duplicated lines, swapped values between lines, inserted random keys, truncations. Every run
// must end with exit code 0, 1 or 2 and say something (a summary or an error), never crash or
// throw out of cli::run (an exception nothing expected is exit code 3, a failure here).
//
// The mutations are deterministic (a fixed seed; DCOL_FUZZ_SEED and DCOL_FUZZ_RUNS override the
// seed and the number of in-process runs). Solves are cut to 3 iterations and write no plots, so
// the runs take seconds, not minutes. A subset also goes through the binary to check for signals.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "cli.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kData = DCOL_DATA_DIR;
const std::string kBinary = DCOL_CLI_BINARY;

std::vector<std::string> shipped_files() {
  std::vector<std::string> texts;
  for (const char* dir : {"problems", "problems/expressions", "problems/examples"}) {
    for (const auto& e : fs::directory_iterator(kData + "/" + dir)) {
      if (e.path().extension() != ".yaml") continue;
      std::ifstream in(e.path(), std::ios::binary);
      std::ostringstream s;
      s << in.rdbuf();
      texts.push_back(s.str());
    }
  }
  return texts;
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

class Mutator {
 public:
  explicit Mutator(unsigned seed) : rng_(seed) {}

  std::string mutate(const std::string& text) {
    std::string s = text;
    const int edits = 1 + pick(3);
    for (int i = 0; i < edits; ++i) s = mutate_once(s);
    return s;
  }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }

  std::string mutate_once(const std::string& s) {
    if (s.empty()) return "x";
    std::vector<std::string> lines = split_lines(s);
    if (lines.empty()) lines.push_back("");
    switch (pick(9)) {
      case 0: {  // flip a byte to anything
        std::string r = s;
        r[static_cast<std::size_t>(pick(static_cast<int>(r.size())))] =
            static_cast<char>(pick(256));
        return r;
      }
      case 1: {  // flip a byte to a character that matters to YAML or expressions
        static const std::string kSpecial = ":-[]{},#&*!|>'\"%@` \t()^+/0123456789.e";
        std::string r = s;
        r[static_cast<std::size_t>(pick(static_cast<int>(r.size())))] =
            kSpecial[static_cast<std::size_t>(pick(static_cast<int>(kSpecial.size())))];
        return r;
      }
      case 2:  // delete a line
        lines.erase(lines.begin() + pick(static_cast<int>(lines.size())));
        return join_lines(lines);
      case 3: {  // duplicate a line
        const int i = pick(static_cast<int>(lines.size()));
        lines.insert(lines.begin() + i, lines[static_cast<std::size_t>(i)]);
        return join_lines(lines);
      }
      case 4: {  // swap the values of two "key: value" lines
        const int a = pick(static_cast<int>(lines.size()));
        const int b = pick(static_cast<int>(lines.size()));
        auto& la = lines[static_cast<std::size_t>(a)];
        auto& lb = lines[static_cast<std::size_t>(b)];
        const std::size_t ca = la.find(": "), cb = lb.find(": ");
        if (ca == std::string::npos || cb == std::string::npos) return join_lines(lines);
        const std::string va = la.substr(ca + 2), vb = lb.substr(cb + 2);
        la = la.substr(0, ca + 2) + vb;
        lb = lb.substr(0, cb + 2) + va;
        return join_lines(lines);
      }
      case 5: {  // insert a random key at a random indentation
        static const char* kKeys[] = {"name",     "states",     "controls", "dynamics", "bounds",
                                      "time",     "grid",       "nodes",    "guess",    "from",
                                      "solver",   "ipopt",      "phases",   "model",    "zzz",
                                      "linkages", "refinement", "path",     "equals",   "initial"};
        static const char* kValues[] = {"1",
                                        "-1",
                                        "[0, 1]",
                                        "{}",
                                        "[]",
                                        "x",
                                        "inf",
                                        "1e308",
                                        "\"(\"",
                                        "[a, b, c]",
                                        "{lower: 2, upper: 1}",
                                        "~",
                                        ""};
        const int i = pick(static_cast<int>(lines.size()) + 1);
        const std::string line = std::string(static_cast<std::size_t>(2 * pick(4)), ' ') +
                                 kKeys[pick(20)] + ": " + kValues[pick(13)];
        lines.insert(lines.begin() + i, line);
        return join_lines(lines);
      }
      case 6: {  // swap two lines
        const int a = pick(static_cast<int>(lines.size()));
        const int b = pick(static_cast<int>(lines.size()));
        std::swap(lines[static_cast<std::size_t>(a)], lines[static_cast<std::size_t>(b)]);
        return join_lines(lines);
      }
      case 7:  // truncate
        return s.substr(0, static_cast<std::size_t>(pick(static_cast<int>(s.size()))));
      default: {  // change a number's digits
        std::string r = s;
        for (int tries = 0; tries < 20; ++tries) {
          const std::size_t i = static_cast<std::size_t>(pick(static_cast<int>(r.size())));
          if (r[i] >= '0' && r[i] <= '9') {
            r[i] = static_cast<char>('0' + pick(10));
            break;
          }
        }
        return r;
      }
    }
  }

  std::mt19937 rng_;
};

unsigned env_or(const char* name, unsigned fallback) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? static_cast<unsigned>(std::strtoul(v, nullptr, 10))
                                    : fallback;
}

TEST(CliFuzz, MutatedProblemFilesEndWithAnExitCodeAndAMessage) {
  const std::vector<std::string> files = shipped_files();
  ASSERT_GE(files.size(), 13u);
  const fs::path dir = fs::temp_directory_path() / "dcol_test_cli_fuzz";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "mutant.yaml").string();
  const std::string out_dir = (dir / "out").string();
  const unsigned seed = env_or("DCOL_FUZZ_SEED", 20240611u);
  const int runs = static_cast<int>(env_or("DCOL_FUZZ_RUNS", 3000u));
  Mutator mutator(seed);
  int counts[3] = {0, 0, 0};
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < runs; ++i) {
    const std::string text = mutator.mutate(files[static_cast<std::size_t>(i) % files.size()]);
    {
      std::ofstream f(path, std::ios::binary);
      f << text;
    }
    // Mostly solves; every tenth a derivative check.
    const std::vector<std::string> args =
        i % 10 == 9
            ? std::vector<std::string>{"check", path, "-q"}
            : std::vector<std::string>{
                  "solve", path, "-o", out_dir, "--quiet", "--no-plots", "--max-iterations", "3"};
    std::ostringstream out, err;
    const int code = dcol::cli::run(args, out, err);
    ASSERT_TRUE(code == 0 || code == 1 || code == 2)
        << "run " << i << " (seed " << seed << ") ended with " << code << ":\n"
        << err.str() << "\n--- input ---\n"
        << text;
    ASSERT_FALSE(out.str().empty() && err.str().empty()) << "run " << i << " said nothing; input:\n"
                                                         << text;
    if (code == 2) {
      ASSERT_FALSE(err.str().empty()) << "bad input without a message; input:\n" << text;
    }
    ++counts[code];
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "[ fuzz     ] " << runs << " runs in " << seconds << " s: " << counts[0]
            << " exit 0, " << counts[1] << " exit 1, " << counts[2] << " exit 2\n";
  // The mutations must reach past the parser, not only trip it.
  EXPECT_GT(counts[0] + counts[1], runs / 20);
  EXPECT_GT(counts[2], runs / 4);
}

TEST(CliFuzz, TheBinaryNeverDiesOfASignal) {
  ASSERT_TRUE(fs::is_regular_file(kBinary)) << kBinary;
  const std::vector<std::string> files = shipped_files();
  const fs::path dir = fs::temp_directory_path() / "dcol_test_cli_fuzz_binary";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = (dir / "mutant.yaml").string();
  Mutator mutator(env_or("DCOL_FUZZ_SEED", 20240611u) + 1);
  for (int i = 0; i < 60; ++i) {
    const std::string text = mutator.mutate(files[static_cast<std::size_t>(i) % files.size()]);
    {
      std::ofstream f(path, std::ios::binary);
      f << text;
    }
    const std::string command = kBinary + " solve " + path + " -o " + (dir / "out").string() +
                                " -q --no-plots --max-iterations 3 > " +
                                (dir / "out.txt").string() + " 2> " + (dir / "err.txt").string();
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << "run " << i << " died of a signal; input:\n" << text;
    const int code = WEXITSTATUS(status);
    ASSERT_TRUE(code == 0 || code == 1 || code == 2)
        << "run " << i << " exit " << code << "; input:\n"
        << text;
    ASSERT_GT(fs::file_size(dir / "out.txt") + fs::file_size(dir / "err.txt"), 0u);
  }
}

}  // namespace
