// The two kinds of failure the library reports: input errors that point at the user's file, and
// broken preconditions of the library API.
#pragma once

#include <stdexcept>
#include <string>

namespace gantry {

// Where a value was written: file, line and column (1-based; 0 when unknown).
struct SourcePosition {
  std::string file;
  int line = 0;
  int column = 0;
};

// "file:line:col" or just "file" when the position is unknown.
std::string to_string(const SourcePosition& pos);

// An error in the user's description of the robot. what() is the complete compiler-style message
// "file:line:col: error: <what>, expected <what>"; the CLI prints it unchanged and exits with 2.
class InputError : public std::runtime_error {
 public:
  InputError(const SourcePosition& pos, const std::string& message);
  const SourcePosition& position() const { return pos_; }
  // the message without the "file:line:col: error: " prefix
  const std::string& detail() const { return detail_; }

 private:
  SourcePosition pos_;
  std::string detail_;
};

// A broken precondition of the library API (wrong sizes, unknown names, non-finite values).
class PreconditionError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void throw_precondition(const char* condition, const std::string& message, const char* file, int line);

}  // namespace gantry

// Checks a precondition of the library API; never compiled out. Throws gantry::PreconditionError
// naming the condition, the message, and the source location.
#define GANTRY_THROW_UNLESS(condition, message)                                                \
  do {                                                                                         \
    if (!(condition)) ::gantry::throw_precondition(#condition, (message), __FILE__, __LINE__); \
  } while (false)
