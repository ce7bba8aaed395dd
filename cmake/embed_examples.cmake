# Writes OUTPUT, a script for the page that sets GANTRY_EXAMPLES to the name and text of each
# scenario of INPUT_DIR (a page opened from file:// may not read the files beside it).
file(GLOB inputs ${INPUT_DIR}/*.toml)
list(SORT inputs)
set(body "")
foreach(file ${inputs})
  get_filename_component(name ${file} NAME)
  file(READ ${file} text)
  # a JavaScript template literal: its backslash, backtick and ${ escaped
  string(REPLACE "\\" "\\\\" text "${text}")
  string(REPLACE "`" "\\`" text "${text}")
  string(REPLACE "\${" "\\\${" text "${text}")
  string(APPEND body "  {name: \"${name}\", text: `${text}`},\n")
endforeach()
file(WRITE ${OUTPUT} "// generated from examples/*.toml by cmake/embed_examples.cmake; do not edit\nvar GANTRY_EXAMPLES = [\n${body}];\n")
