# Runs `fracopt validate` in an empty directory and checks the exit code, the message, and that
# nothing was written. Arguments: -DFRACOPT=<binary> -DDESIGN=<file> -DEXPECT_RC=<0|2>
# -DEXPECT_TEXT=<fragment of the output> -DWORK=<scratch dir>
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
execute_process(COMMAND "${FRACOPT}" validate "${DESIGN}" WORKING_DIRECTORY "${WORK}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${out}${err}" "${EXPECT_TEXT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "output lacks '${EXPECT_TEXT}'\nstdout: ${out}\nstderr: ${err}")
endif()
file(GLOB left "${WORK}/*" "${WORK}/.*")
if(left)
  message(FATAL_ERROR "validate wrote files: ${left}")
endif()
file(REMOVE_RECURSE "${WORK}")
