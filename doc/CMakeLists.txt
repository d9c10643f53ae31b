# `cmake --build build --target doc`: the HTML manual in build/doc/html (scripts/doc.sh, which
# fails on any Doxygen warning); not part of the default build
add_custom_target(doc COMMAND bash "${CMAKE_CURRENT_SOURCE_DIR}/../scripts/doc.sh" "${CMAKE_CURRENT_BINARY_DIR}"
                  COMMENT "Building the HTML manual with Doxygen" USES_TERMINAL VERBATIM)
