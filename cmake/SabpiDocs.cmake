# SPDX-License-Identifier: MIT
# The API reference: `cmake --build <build> --target docs` runs Doxygen over include/sabpi and
# writes HTML to <build>/docs/html (never into the source tree). Any Doxygen warning fails the
# run (WARN_AS_ERROR = FAIL_ON_WARNINGS); tests/quality's quality.doxygen runs the same
# configuration, so a broken doc comment fails the quality gates. Without doxygen the target
# still exists and fails, saying what to install.
find_package(Doxygen 1.9 QUIET)
if(DOXYGEN_FOUND)
  set(DOXYGEN_PROJECT_NAME "sabpi")
  set(DOXYGEN_PROJECT_NUMBER "${PROJECT_VERSION}")
  set(DOXYGEN_PROJECT_BRIEF "${PROJECT_DESCRIPTION}")
  set(DOXYGEN_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/docs")
  set(DOXYGEN_STRIP_FROM_PATH "${PROJECT_SOURCE_DIR}/include")
  set(DOXYGEN_STRIP_FROM_INC_PATH "${PROJECT_SOURCE_DIR}/include")
  set(DOXYGEN_USE_MDFILE_AS_MAINPAGE "${PROJECT_SOURCE_DIR}/docs/api/mainpage.md")
  set(DOXYGEN_FILE_PATTERNS "*.hpp" "*.md")
  set(DOXYGEN_RECURSIVE YES)
  # Everything public, documented or not, but no internals.
  set(DOXYGEN_EXTRACT_ALL YES)
  set(DOXYGEN_EXCLUDE_PATTERNS "*/detail/*")
  set(DOXYGEN_EXCLUDE_SYMBOLS "detail" "sabpi::detail")
  set(DOXYGEN_WARN_AS_ERROR FAIL_ON_WARNINGS)
  set(DOXYGEN_QUIET YES)
  set(DOXYGEN_GENERATE_HTML YES)
  set(DOXYGEN_GENERATE_LATEX NO)
  set(DOXYGEN_HAVE_DOT NO)  # graphviz is not a dependency; no graphs
  set(DOXYGEN_SORT_MEMBER_DOCS NO)  # members in declaration order, as the headers explain them
  doxygen_add_docs(docs "${PROJECT_SOURCE_DIR}/docs/api/mainpage.md"
                   "${PROJECT_SOURCE_DIR}/include/sabpi"
                   COMMENT "API reference: ${PROJECT_BINARY_DIR}/docs/html/index.html")
  set(SABPI_DOXYFILE "${PROJECT_BINARY_DIR}/Doxyfile.docs")
else()
  add_custom_target(docs COMMAND "${CMAKE_COMMAND}" -E echo
                                 "doxygen not found: run scripts/install-deps.sh"
                    COMMAND "${CMAKE_COMMAND}" -E false)
  set(SABPI_DOXYFILE "")
endif()
