// The dcol command-line tool; the commands live in the CLI layer (cli.hpp).
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  return dcol::cli::run(args, std::cout, std::cerr);
}
