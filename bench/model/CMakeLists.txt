# URDF loading time on generated long chains (the loader is iterative and its tree checks are
# linear in the number of links).
wbp_add_bench(model_loading_bench SOURCES model_loading_bench.cc LIBS wbp::core)
