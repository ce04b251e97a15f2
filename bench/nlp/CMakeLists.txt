# Evaluation cost of a many-knot problem (Google Benchmark); results in docs/benchmarks.md.
wbp_add_bench(nlp_knots_bench SOURCES nlp_knots_bench.cc LIBS wbp_planning)
