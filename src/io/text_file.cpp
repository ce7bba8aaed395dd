#include "gantry/io/text_file.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "gantry/core/error.hpp"

namespace gantry {

std::string read_text_file(const std::string& path, std::string_view what, size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError({path, 0, 0}, fmt::format("is a directory, expected a {} file", what));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, fmt::format("cannot open the file, expected a readable {} file", what));
  // read one byte past the limit, never more: a huge file or a device does not fill the memory
  std::string text(max_bytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<size_t>(in.gcount()));
  if (in.bad()) throw InputError({path, 0, 0}, fmt::format("cannot read the file, expected a readable {} file", what));
  if (text.size() > max_bytes) {
    const auto size = std::filesystem::file_size(path, ec);
    const std::string got = ec ? fmt::format("more than {} bytes", max_bytes) : fmt::format("{} bytes", size);
    throw InputError({path, 0, 0}, fmt::format("{}, expected a {} of at most {} MiB ({} bytes)", got, what,
                                               max_bytes / (1024 * 1024), max_bytes));
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InputError({path, 1, 1}, fmt::format("the file is empty, expected a {}", what));
  return text;
}

}  // namespace gantry
