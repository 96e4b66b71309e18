// Writes the compiled sweeps of the functions of tape_functions.hpp into the directory given,
// one file each, for test_compiled_tape to build in.
#include <fstream>
#include <iostream>
#include <string>

#include "dcol/ad/function.hpp"
#include "tape_functions.hpp"

namespace {

bool write(const std::string& path, const dcol::ad::VectorFunction& f) {
  const std::string source = f.tape_source(f.name());
  if (source.empty()) {
    std::cerr << "write_test_tapes: " << f.name() << " has no single-plan tape\n";
    return false;
  }
  std::ofstream file(path);
  file << source;
  return static_cast<bool>(file.flush());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: write_test_tapes <directory>\n";
    return 2;
  }
  using dcol::ad::make_ad_function;
  const std::string dir = argv[1];
  const bool ok = write(dir + "/all_operations_tape.cpp",
                        make_ad_function("all operations", 5, 8, dcol::test::AllOperations{})) &&
                  write(dir + "/windows13_tape.cpp",
                        make_ad_function("windows 13", 13, 14, dcol::test::SlidingWindows<13>{})) &&
                  write(dir + "/windows27_tape.cpp",
                        make_ad_function("windows 27", 27, 28, dcol::test::SlidingWindows<27>{})) &&
                  write(dir + "/branching_tape.cpp",
                        make_ad_function("branching", 2, 2, dcol::test::Branching{}));
  return ok ? 0 : 1;
}
