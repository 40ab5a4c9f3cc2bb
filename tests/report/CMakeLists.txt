vp_test(test_report SOURCES test_report.cpp LIBS vp_report LABELS unit)
