# The web build's dependencies: toml++, fmt (header-only), Eigen and nlohmann-json from their
# Debian folders, each linked into one build-tree folder, since /usr/include itself would bring
# glibc's headers into the wasm32 build. cairo, PLplot, libcsv and CLI11 are not used.
set(GANTRY_WEB_INCLUDE ${CMAKE_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${GANTRY_WEB_INCLUDE})
foreach(link toml++:/usr/include/toml++ fmt:/usr/include/fmt Eigen:/usr/include/eigen3/Eigen
             nlohmann:/usr/include/nlohmann)
  string(REPLACE ":" ";" parts ${link})
  list(GET parts 0 name)
  list(GET parts 1 folder)
  if(NOT EXISTS ${folder})
    message(FATAL_ERROR "${folder} is missing: scripts/build-web.sh installs the Debian packages")
  endif()
  file(CREATE_LINK ${folder} ${GANTRY_WEB_INCLUDE}/${name} SYMBOLIC)
endforeach()
foreach(target Eigen3::Eigen tomlplusplus::tomlplusplus fmt::fmt nlohmann_json::nlohmann_json)
  add_library(${target} INTERFACE IMPORTED)
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${GANTRY_WEB_INCLUDE})
endforeach()
set_target_properties(fmt::fmt PROPERTIES INTERFACE_COMPILE_DEFINITIONS FMT_HEADER_ONLY)
# toml++ and the input errors throw: exceptions on (emscripten ignores them by default)
add_compile_options(-fexceptions)
add_link_options(-fexceptions)
