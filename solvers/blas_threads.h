#pragma once
/// @file
/// The number of threads of the process' BLAS. MUMPS (IPOPT's linear solver), CHOLMOD (Ceres)
/// and LAPACK call the BLAS that libblas.so.3 resolves to; where that is OpenBLAS' pthread
/// build, it starts a thread per core on every large enough call. On the small dense fronts of
/// these problems that costs CPU and saves no time (on 2 cores, twice the CPU and a slower
/// walk: docs/benchmarks.md "BLAS"), so the solvers run it with one thread
/// (CommonSolverOptions::blas_threads).

#include <string>

namespace wbp {

/// If the process' BLAS is OpenBLAS (its `openblas_set_num_threads` is loaded) and none of
/// OPENBLAS_NUM_THREADS, GOTO_NUM_THREADS and OMP_NUM_THREADS is set (a user's choice wins),
/// sets its thread count to `threads` (>= 1). Thread-safe; calls OpenBLAS only when the count
/// changes. Returns what it did, for logs: "openblas: 1 thread", "openblas: left at
/// OPENBLAS_NUM_THREADS", "not openblas".
std::string LimitBlasThreads(int threads);

}  // namespace wbp
