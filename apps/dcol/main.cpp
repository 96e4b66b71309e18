// The dcol command-line tool; the commands live in the CLI layer (cli.hpp).
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  // The executable itself, for the child processes of a parallel sweep.
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  dcol::cli::set_executable_path(!ec ? self.string() : std::string(argv[0]));
  return dcol::cli::run(args, std::cout, std::cerr);
}
