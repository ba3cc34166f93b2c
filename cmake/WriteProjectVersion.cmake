# Writes OUT, the body of project_version.hpp's functions: the project's VERSION and the git
# commit of SOURCE_DIR ("-dirty" with uncommitted changes to tracked files; "unknown" outside a
# checkout or without git). Run at configure time and before every build; file(CONFIGURE)
# rewrites OUT only when its text changes, so that nothing recompiles for nothing.
set(commit unknown)
find_program(git_program git)
if(git_program)
  execute_process(COMMAND ${git_program} -C ${SOURCE_DIR} describe --always --dirty --abbrev=12
                  OUTPUT_VARIABLE described RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND described)
    set(commit ${described})
  endif()
endif()
string(CONCAT text "// Written by cmake/WriteProjectVersion.cmake at build time: not to be edited.\n"
                   "#include \"project_version.hpp\"\n\n"
                   "const char* project::version() { return \"${VERSION}\"; }\n"
                   "const char* project::commit() { return \"${commit}\"; }\n")
file(CONFIGURE OUTPUT ${OUT} CONTENT "${text}")
