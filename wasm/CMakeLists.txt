# The WebAssembly build of the core: an ES module factory (createAscent) and
# its .wasm, copied next to the web code that imports them.

# Debian's nlohmann_json package exports /usr/include as its include directory,
# which puts the host's C library headers ahead of Emscripten's sysroot
# ("bits/libc-header-start.h not found"). Point the imported target at a
# directory that holds only the nlohmann headers. The core links the target
# too, and target properties are read at generation time, so this covers it.
get_target_property(ASCENT_JSON_INCLUDES nlohmann_json::nlohmann_json INTERFACE_INCLUDE_DIRECTORIES)
list(GET ASCENT_JSON_INCLUDES 0 ASCENT_JSON_INCLUDE)
set(ASCENT_JSON_ONLY "${CMAKE_BINARY_DIR}/nlohmann-json-include")
file(MAKE_DIRECTORY "${ASCENT_JSON_ONLY}")
file(CREATE_LINK "${ASCENT_JSON_INCLUDE}/nlohmann" "${ASCENT_JSON_ONLY}/nlohmann" SYMBOLIC)
set_target_properties(nlohmann_json::nlohmann_json PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${ASCENT_JSON_ONLY}")

add_executable(ascent_wasm bindings.cpp marshal.cpp)
target_link_libraries(ascent_wasm PRIVATE ascent::core)
target_compile_definitions(ascent_wasm PRIVATE ASCENT_VERSION="${PROJECT_VERSION}")
target_compile_options(ascent_wasm PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
set_target_properties(ascent_wasm PROPERTIES OUTPUT_NAME ascent SUFFIX ".mjs")
target_link_options(ascent_wasm PRIVATE --bind -O3
  "SHELL:-s MODULARIZE=1" "SHELL:-s EXPORT_ES6=1" "SHELL:-s EXPORT_NAME=createAscent"
  "SHELL:-s ENVIRONMENT=web,worker" "SHELL:-s ALLOW_MEMORY_GROWTH=1" "SHELL:-s FILESYSTEM=0")

set(ASCENT_WEB_GENERATED "${PROJECT_SOURCE_DIR}/web/src/generated" CACHE PATH
    "Where ascent.mjs and ascent.wasm are copied for the web build")
add_custom_command(TARGET ascent_wasm POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E make_directory ${ASCENT_WEB_GENERATED}
  COMMAND ${CMAKE_COMMAND} -E copy $<TARGET_FILE_DIR:ascent_wasm>/ascent.mjs
          $<TARGET_FILE_DIR:ascent_wasm>/ascent.wasm ${ASCENT_WEB_GENERATED}
  COMMENT "Copying ascent.mjs and ascent.wasm to ${ASCENT_WEB_GENERATED}")
# The hand-written types, beside the module they describe (TypeScript looks
# for ascent.d.mts next to ascent.mjs); re-copied whenever the file changes.
configure_file(ascent.d.ts "${ASCENT_WEB_GENERATED}/ascent.d.mts" COPYONLY)
