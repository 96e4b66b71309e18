// The optimal string alignment distance (insertions, deletions, substitutions and swaps of
// neighbours, each one edit), for "did you mean" suggestions in error messages.
#pragma once

#include <string>

namespace dcol::io {

int edit_distance(const std::string& a, const std::string& b);

}  // namespace dcol::io
