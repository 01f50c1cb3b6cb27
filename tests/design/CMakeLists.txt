fracopt_test(design_parse_test SOURCES design_parse_test.cpp DEPS fracopt_design)
fracopt_test(design_bad_designs_test SOURCES bad_designs_test.cpp DEPS fracopt_design)
fracopt_test(design_shipped_designs_test SOURCES shipped_designs_test.cpp DEPS fracopt_design)

# The command-line contract: exit code 2 with the pointer on stderr, exit 0 for a good design,
# and nothing written in either case.
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/bad)
foreach(case IN ITEMS
        "negative-viscosity|2|/fluid/viscosity_mPa_s: must be > 0, got -3"
        "unknown-key-typo|2|/slot/lenght_mm: unknown key"
        "nan-velocity|2|:8:21: syntax error"
        "empty|2|the file is empty")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 rc)
  list(GET parts 2 text)
  add_test(NAME design.cli.validate.${name}
           COMMAND ${CMAKE_COMMAND} -DFRACOPT=$<TARGET_FILE:fracopt> -DDESIGN=${bad}/${name}.json
                   -DEXPECT_RC=${rc} -DEXPECT_TEXT=${text}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_validate.cmake)
endforeach()
add_test(NAME design.cli.validate.well-x-stage
         COMMAND ${CMAKE_COMMAND} -DFRACOPT=$<TARGET_FILE:fracopt>
                 -DDESIGN=${PROJECT_SOURCE_DIR}/designs/well-x-stage.json -DEXPECT_RC=0
                 "-DEXPECT_TEXT=well-x-stage.json: ok" -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_ok
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_validate.cmake)
add_test(NAME design.cli.validate.missing_file
         COMMAND ${CMAKE_COMMAND} -DFRACOPT=$<TARGET_FILE:fracopt>
                 -DDESIGN=${bad}/does-not-exist.json -DEXPECT_RC=2 "-DEXPECT_TEXT=no such file"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_missing
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_validate.cmake)
# Several files: every one is checked, the good one says ok, the bad one its pointer, exit 2.
add_test(NAME design.cli.validate.several
         COMMAND ${CMAKE_COMMAND} -DFRACOPT=$<TARGET_FILE:fracopt>
                 "-DDESIGN=${PROJECT_SOURCE_DIR}/designs/paper-base-case.json|${bad}/poisson-half.json"
                 -DEXPECT_RC=2
                 "-DEXPECT_TEXT=paper-base-case.json: ok|/proppant/poisson_ratio: must be in [0, 0.5)"
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_several
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_validate.cmake)
add_test(NAME design.cli.describe COMMAND fracopt validate --describe)
set_tests_properties(design.cli.describe PROPERTIES PASS_REGULAR_EXPRESSION
                     "/injection/concentration +number +\\(required\\) +in \\[0, 0.5\\)")

# What users read stays byte-identical when the key table is rebuilt: the golden files were
# written by the table as it stood before (regenerate them only for a change meant to be seen).
add_test(NAME design.golden.describe
         COMMAND ${CMAKE_COMMAND} -DFRACOPT=$<TARGET_FILE:fracopt> -DARGS=--describe
                 -DDIR=${CMAKE_CURRENT_SOURCE_DIR} -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/describe.txt
                 -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/describe.actual
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_output.cmake)
file(GLOB bad_designs RELATIVE ${bad} ${bad}/*.json)
list(SORT bad_designs)
list(JOIN bad_designs "|" bad_designs)
add_test(NAME design.golden.bad_messages
         COMMAND ${CMAKE_COMMAND} -DFRACOPT=$<TARGET_FILE:fracopt> "-DARGS=${bad_designs}"
                 -DDIR=${bad} -DGOLDEN=${CMAKE_CURRENT_SOURCE_DIR}/golden/bad-messages.txt
                 -DACTUAL=${CMAKE_CURRENT_BINARY_DIR}/bad-messages.actual
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_output.cmake)
