fracopt_test(report_test SOURCES report_test.cpp DEPS fracopt_report)
fracopt_test(report_surrogate_test SOURCES surrogate_report_test.cpp DEPS fracopt_report)
# The command-line contract: a bad results file is exit 2 with the reason, nothing written.
set(work ${CMAKE_CURRENT_BINARY_DIR}/cli)
foreach(case IN ITEMS "missing|${work}_missing/none.h5|no such results file|missing"
                      "not_hdf5|${work}_not_hdf5/not-hdf5.h5|not an HDF5 file|not_hdf5")
  string(REPLACE "|" ";" parts "${case}")
  list(GET parts 0 name)
  list(GET parts 1 file)
  list(GET parts 2 text)
  add_test(NAME report.cli.${name}
           COMMAND ${CMAKE_COMMAND} -DFRACOPT=$<TARGET_FILE:fracopt> -DRESULTS=${file}
                   -DEXPECT_RC=2 -DEXPECT_TEXT=${text} -DWORK=${work}_${name}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_report.cmake)
endforeach()
