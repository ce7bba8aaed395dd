#include "gantry/core/error.hpp"

#include <fmt/format.h>

namespace gantry {

std::string to_string(const SourcePosition& pos) {
  if (pos.line <= 0) return pos.file;
  return fmt::format("{}:{}:{}", pos.file, pos.line, pos.column);
}

InputError::InputError(const SourcePosition& pos, const std::string& message)
    : std::runtime_error(fmt::format("{}: error: {}", to_string(pos), message)), pos_(pos), detail_(message) {}

void throw_precondition(const char* condition, const std::string& message, const char* file, int line) {
  throw PreconditionError(fmt::format("precondition failed: {} ({}) at {}:{}", message, condition, file, line));
}

}  // namespace gantry
