// What reading and compiling a scenario have to say besides its errors: questionable but
// accepted input (an absurd mass, a lever of kilometres), each with its file position. Errors
// are InputError exceptions; these are collected here and printed by the caller.
#pragma once

#include <string>
#include <vector>

namespace gantry {

struct Diagnostics {
  std::vector<std::string> warnings;  // "file:line:col: warning: ...", in reading order
};

}  // namespace gantry
