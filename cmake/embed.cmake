# Writes OUTPUT, a C++ source that defines gantry::embedded_fp4_toml() returning INPUT's text.
file(READ ${INPUT} text)
set(delim "GANTRY_TOML")
file(WRITE ${OUTPUT} "// generated from data/fp4.toml by cmake/embed.cmake; do not edit\n#include <string_view>\nnamespace gantry {\nstd::string_view embedded_fp4_toml() {\n  return R\"${delim}(${text})${delim}\";\n}\n}  // namespace gantry\n")
