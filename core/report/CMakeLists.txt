vp_stage(report
  SOURCES dissimilarity_map.cpp html_report.cpp model_labels.cpp precision_recall_plot.cpp
  DEPS vp_render vp_similarity)
