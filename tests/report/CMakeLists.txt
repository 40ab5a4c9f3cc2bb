vp_test(test_report SOURCES test_report.cpp test_model_labels.cpp LIBS vp_report LABELS unit)
