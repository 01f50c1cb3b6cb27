# Runs `fracopt report RESULTS --out WORK/out` and checks the exit code, a fragment of the
# output and, for a failure, that nothing was written. Arguments: -DFRACOPT=<binary>
# -DRESULTS=<file> -DEXPECT_RC=<n> -DEXPECT_TEXT=<fragment> -DWORK=<scratch dir>.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/not-hdf5.h5" "plain text, not HDF5\n")
execute_process(COMMAND "${FRACOPT}" report "${RESULTS}" --out "${WORK}/out"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL EXPECT_RC)
  message(FATAL_ERROR "exit code ${rc}, expected ${EXPECT_RC}\nstdout: ${out}\nstderr: ${err}")
endif()
string(FIND "${out}${err}" "${EXPECT_TEXT}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "output lacks '${EXPECT_TEXT}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT rc EQUAL 0 AND EXISTS "${WORK}/out")
  message(FATAL_ERROR "report wrote ${WORK}/out for a bad results file")
endif()
file(REMOVE_RECURSE "${WORK}")
