// Writes the compiled sweeps of the shipped models' tapes (dcol/ad/compiled_tape.hpp):
//   dcol_write_tapes <source dir>
// writes <source dir>/src/models/shuttle_arm_tape.cpp. Run it (the build's target
// write_tapes does) after a change to the shuttle-arm model; until then the model's tape is
// interpreted, which test_compiled_tape reports.
#include <fstream>
#include <iostream>
#include <string>

#include "dcol/models/shuttle_problems.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: dcol_write_tapes <source dir>\n";
    return 2;
  }
  const std::string path = std::string(argv[1]) + "/src/models/shuttle_arm_tape.cpp";
  std::ofstream file(path);
  file << dcol::models::shuttle_arm_tape_source();
  if (!file.flush()) {
    std::cerr << "dcol_write_tapes: cannot write " << path << "\n";
    return 1;
  }
  std::cout << "wrote " << path << "\n";
  return 0;
}
