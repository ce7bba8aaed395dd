// std::from_chars for a double, also where the standard library lacks it (libc++ of the web
// build): there the same characters are read with strtod, which sees only what from_chars
// would (no blank, '+' or hexadecimal prefix before the number).
#pragma once

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdlib>
#include <string>
#include <system_error>

namespace gantry {

// from_chars of a double through strtod: the longest run that can belong to a decimal number,
// or inf / nan after a minus, is copied and read (tests/core/number_chars_test.cpp holds it to
// std::from_chars)
inline std::from_chars_result strtod_from_chars(const char* first, const char* last, double& value) {
  const char* p = first;
  if (p < last && *p == '-') ++p;
  const bool word = p < last && (*p == 'i' || *p == 'I' || *p == 'n' || *p == 'N');
  const auto allowed = [word](char c) {
    return word ? std::isalpha(static_cast<unsigned char>(c)) != 0
                : (c >= '0' && c <= '9') || c == '.' || c == 'e' || c == 'E' || c == '+' || c == '-';
  };
  while (p < last && allowed(*p)) ++p;
  std::string text(first, p);
  // "0x" is a zero followed by an x for from_chars
  if (const size_t x = text.find_first_of("xX"); x != std::string::npos && !word) text.resize(x);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  const std::ptrdiff_t used = end - text.c_str();
  if (used == 0 || (text[0] != '-' && !(text[0] >= '0' && text[0] <= '9') && text[0] != '.' && !word))
    return {first, std::errc::invalid_argument};
  if (errno == ERANGE) return {first + used, std::errc::result_out_of_range};
  value = v;
  return {first + used, std::errc{}};
}

inline std::from_chars_result double_from_chars(const char* first, const char* last, double& value) {
#if defined(__cpp_lib_to_chars) || !defined(_LIBCPP_VERSION)
  return std::from_chars(first, last, value);
#else
  return strtod_from_chars(first, last, value);
#endif
}

}  // namespace gantry
