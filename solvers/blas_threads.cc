#include "solvers/blas_threads.h"

#include <dlfcn.h>

#include <cstdlib>
#include <mutex>

namespace wbp {

std::string LimitBlasThreads(int threads) {
  static std::mutex mutex;
  static int current = 0;  // 0: not set by us
  std::lock_guard<std::mutex> lock(mutex);
  using SetThreads = void (*)(int);
  const auto set = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
  if (!set) return "not openblas";
  for (const char* variable : {"OPENBLAS_NUM_THREADS", "GOTO_NUM_THREADS", "OMP_NUM_THREADS"}) {
    if (std::getenv(variable)) return std::string("openblas: left at ") + variable;
  }
  if (threads < 1) threads = 1;
  if (threads != current) {
    set(threads);
    current = threads;
  }
  return "openblas: " + std::to_string(threads) + (threads == 1 ? " thread" : " threads");
}

}  // namespace wbp
