# Kinematics benchmarks (Google Benchmark); results in docs/benchmarks.md, "Kinematics".
wbp_add_bench(bench_kinematics SOURCES kinematics_bench.cc LIBS wbp::core)
