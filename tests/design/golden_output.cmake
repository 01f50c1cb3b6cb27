# Runs `fracopt validate ARGS` in DIR and compares what it prints (stdout, then stderr) with a
# golden file byte for byte: the key table and the validation messages are what users read, and
# a refactoring of the table must not change a character of them.
# Arguments: -DFRACOPT=<binary> -DARGS=<a|b|c> -DDIR=<working dir> -DGOLDEN=<file>
# -DACTUAL=<where the differing output is left>
string(REPLACE "|" ";" args "${ARGS}")
execute_process(COMMAND "${FRACOPT}" validate ${args} WORKING_DIRECTORY "${DIR}"
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
file(READ "${GOLDEN}" expected)
if(NOT "${out}${err}" STREQUAL "${expected}")
  file(WRITE "${ACTUAL}" "${out}${err}")
  message(FATAL_ERROR "output differs from ${GOLDEN}: diff it with ${ACTUAL}")
endif()
