# IK benchmark: humanoid reach over 100 seeded targets per backend (a CLI timing run).
wbp_add_bench(ik_humanoid_reach_bench SOURCES ik_humanoid_reach_bench.cc reach_postures.cc
  LIBS wbp_planning)
# The same robot with the natural formulation of issue 7 (feet by position + orientation).
wbp_add_bench(ik_humanoid_natural_bench SOURCES ik_humanoid_natural_bench.cc reach_postures.cc
  LIBS wbp_planning)
