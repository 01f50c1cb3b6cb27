# End-to-end checks of the command-line contract (exit codes, help), run against the built binary.
add_test(NAME cli.version COMMAND fracopt --version)
set_tests_properties(cli.version PROPERTIES PASS_REGULAR_EXPRESSION "^fracopt [0-9]+\\.[0-9]+\\.[0-9]+")
add_test(NAME cli.unknown_command COMMAND fracopt frobnicate)
set_tests_properties(cli.unknown_command PROPERTIES WILL_FAIL TRUE)
foreach(cmd validate simulate optimize sweep report bench)
  add_test(NAME cli.help.${cmd} COMMAND fracopt ${cmd} --help)
  set_tests_properties(cli.help.${cmd} PROPERTIES PASS_REGULAR_EXPRESSION "Usage:")
endforeach()
