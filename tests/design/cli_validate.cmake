# Runs `fracopt validate` in an empty directory and checks the exit code, the message, and that
# nothing was written. Arguments: -DFRACOPT=<binary> -DDESIGN=<file> -DEXPECT_RC=<0|2>
# -DEXPECT_TEXT=<fragment of the output> -DWORK=<scratch dir>; DESIGN and EXPECT_TEXT may hold
# several entries separated by "|" (every fragment must appear).
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
string(REPLACE "|" ";" designs "${DESIGN}")
string(REPLACE "|" ";" texts "${EXPECT_TEXT}")
execute_process(COMMAND "${FRACOPT}" validate ${designs} WORKING_DIRECTORY "${WORK}"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}\nstdout: ${out}\nstderr: ${err}")
endif()
foreach(text IN LISTS texts)
  string(FIND "${out}${err}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "output lacks '${text}'\nstdout: ${out}\nstderr: ${err}")
  endif()
endforeach()
file(GLOB left "${WORK}/*" "${WORK}/.*")
if(left)
  message(FATAL_ERROR "validate wrote files: ${left}")
endif()
file(REMOVE_RECURSE "${WORK}")
