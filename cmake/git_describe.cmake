# Run at every build (src/core/CMakeLists.txt): writes OUT with FLYER_GIT_DESCRIBE, the output
# of `git describe` in SRC (empty outside a checkout). file(CONFIGURE) rewrites OUT only when
# the text changes, so a build without a new commit recompiles nothing.
execute_process(COMMAND git describe --tags --always --dirty
                WORKING_DIRECTORY "${SRC}"
                OUTPUT_VARIABLE describe OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE status ERROR_QUIET)
if(NOT status EQUAL 0)
  set(describe "")
endif()
file(CONFIGURE OUTPUT "${OUT}" CONTENT "#define FLYER_GIT_DESCRIBE \"${describe}\"\n")
