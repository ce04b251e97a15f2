# Sources of wbp::core's NLP part.
target_sources(wbp_core PRIVATE variable_block.cc constraint_block.cc problem.cc
  derivative_checker.cc violation_report.cc)
