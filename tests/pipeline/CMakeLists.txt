# core/pipeline: the settings vocabulary the command line and the server share.
vp_test(test_pipeline_settings SOURCES test_settings_vocabulary.cpp LIBS vp_pipeline LABELS unit)
