# Sources of wbp::core's robot-model part.
target_sources(wbp_core PRIVATE model.cc)
