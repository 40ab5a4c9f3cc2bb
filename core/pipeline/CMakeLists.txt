vp_stage(pipeline
  SOURCES ingest.cpp settings_vocabulary.cpp
  DEPS vp_channel vp_saliency vp_selection vp_occlusion vp_render vp_similarity)
