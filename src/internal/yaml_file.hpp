// Internal: reading a YAML (or JSON) file with yaml-cpp, its failures as InputErrors that name
// the file, line and column. Not installed; yaml-cpp stays out of public headers.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "dcol/core/error.hpp"

namespace dcol::internal {

inline YAML::Node load_yaml_file(const std::string& path, const char* what) {
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw InputError(path + ": cannot open the " + what);
  } catch (const YAML::ParserException& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ":" +
                     std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
}

}  // namespace dcol::internal
