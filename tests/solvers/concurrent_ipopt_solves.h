#pragma once
/// @file
/// IPOPT solves of HS071 in two threads at once, recording when each solve's iterations ran,
/// to tell whether solves overlapped (for the tests of the MUMPS protection).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "solvers/ipopt/ipopt_solver.h"
#include "tests/solvers/solver_test_problems.h"

namespace wbp::solvers_testing {

/// Runs `per_thread` HS071 solves in each of two threads. Returns the number solved to the
/// optimum; *overlapped tells whether the iterations of two solves (from their first to their
/// last iteration callback) ever overlapped in time.
inline int ConcurrentHs71Solves(int per_thread, bool* overlapped) {
  using Clock = std::chrono::steady_clock;
  std::mutex mutex;
  std::vector<std::pair<Clock::time_point, Clock::time_point>> spans;
  int solved = 0;
  auto work = [&] {
    for (int i = 0; i < per_thread; ++i) {
      Clock::time_point first = Clock::time_point::max(), last = Clock::time_point::min();
      IpoptOptions options;
      options.ipopt_linear_solver = "mumps";  // The solves the MUMPS protection is about.
      options.callback = [&](const IterationInfo&) {
        const Clock::time_point now = Clock::now();
        first = std::min(first, now);
        last = std::max(last, now);
        return true;
      };
      Problem problem = MakeHs71Problem();
      const SolveResult result = IpoptSolver(options).Solve(problem);
      std::lock_guard<std::mutex> lock(mutex);
      spans.emplace_back(first, last);
      if (result.ok() && std::abs(result.cost - kHs71Optimum) < 1e-6) ++solved;
    }
  };
  std::thread a(work), b(work);
  a.join();
  b.join();
  *overlapped = false;
  for (size_t i = 0; i < spans.size(); ++i)
    for (size_t j = i + 1; j < spans.size(); ++j)
      if (spans[i].first <= spans[j].second && spans[j].first <= spans[i].second)
        *overlapped = true;
  return solved;
}

}  // namespace wbp::solvers_testing
