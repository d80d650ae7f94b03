# Writes the version header with `git describe` of the sources now: run by the
# selm_version target at every build (not only at configure), so an output's
# selm_git names the sources its binary was built from. configure_file rewrites the
# header only when the text changes, so an unchanged tree recompiles nothing.
#   cmake -DSOURCE_DIR=... -DVERSION_IN=... -DVERSION_OUT=... -DPROJECT_VERSION=... -P
execute_process(COMMAND git describe --always --dirty --tags
                WORKING_DIRECTORY ${SOURCE_DIR}
                OUTPUT_VARIABLE SELM_GIT_DESCRIBE
                OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SELM_GIT_DESCRIBE)
  set(SELM_GIT_DESCRIBE "unknown")
endif()
configure_file(${VERSION_IN} ${VERSION_OUT})
