fracopt_test(report_test SOURCES report_test.cpp DEPS fracopt_report)
