// Reads a user's text file whole, with the checks every input file gets: not a directory,
// readable, at most max_bytes (never reading more than one byte past it), not empty. `what` names
// the kind of file in the messages ("scenario", "URDF"): InputError at the file.
#pragma once

#include <string>
#include <string_view>

namespace gantry {

std::string read_text_file(const std::string& path, std::string_view what, size_t max_bytes);

}  // namespace gantry
