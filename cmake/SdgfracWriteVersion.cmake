# Writes BINARY_DIR/generated/sdgfrac/version.hpp from SOURCE_DIR's git
# revision (with -dirty for uncommitted changes to tracked files). Run at
# configure time and, by the sdgfrac_version target, at every build, so that
# stores record the revision that was built; configure_file rewrites the
# header only when its text changes (no rebuild otherwise).
# Needs SOURCE_DIR, BINARY_DIR, PROJECT_VERSION and SDGFRAC_PYTHON.
execute_process(COMMAND git rev-parse --short=12 HEAD
  WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE SDGFRAC_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
  RESULT_VARIABLE _git_rc ERROR_QUIET)
if(NOT _git_rc EQUAL 0 OR NOT SDGFRAC_GIT_REVISION)
  set(SDGFRAC_GIT_REVISION "unknown")
endif()
execute_process(COMMAND git status --porcelain --untracked-files=no
  WORKING_DIRECTORY ${SOURCE_DIR}
  OUTPUT_VARIABLE _dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(_dirty)
  set(SDGFRAC_GIT_REVISION "${SDGFRAC_GIT_REVISION}-dirty")
endif()
configure_file(${SOURCE_DIR}/cmake/version.hpp.in ${BINARY_DIR}/generated/sdgfrac/version.hpp @ONLY)
