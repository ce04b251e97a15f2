// Solve time and iterations of every solver backend on the pendulum swing-up trajectory
// problem (3 variables and 2 dynamics rows per knot, banded) for a range of knot counts.
// Prints a Markdown table; docs/benchmarks.md records a run.
//
//   solver_benchmark [--knots 10,20,50,100,200] [--repeats 3] [--slsqp-budget 30]
//                    [--resolve-knots 41,101] [--resolve-only 1]
//
// Each (backend, N) is solved `repeats` times from the problem's own initial guess and the
// median wall time is reported (a single run once a solve takes over 2 s). SLSQP is dense
// (cost per iteration ~ n^3), so it is skipped at a size where its time, extrapolated
// cubically from the previous size, would exceed --slsqp-budget seconds.
//
// A second table measures re-planning: the swing-up over 2 s is solved, then the same knots
// over 2.04 s (the goal reached 2% later) are solved cold (from the problem's initial guess)
// and warm (WarmStart::FromResult of the first solution: x and multipliers; IPOPT uses both,
// SLSQP and Ceres only x), and from the first solution's x alone. Medians of `repeats` runs of
// iterations and wall time.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "solvers/solver.h"
#include "tests/nlp/test_problems.h"
#ifdef WBP_BENCH_HAVE_IPOPT
#include "solvers/ipopt/ipopt_solver.h"
#endif

namespace {

struct Row {
  std::string backend;
  int knots = 0;
  int variables = 0;
  int constraints = 0;
  int jacobian_nnz = 0;
  std::string status;
  int iterations = 0;
  double seconds = 0.0;
  double cost = 0.0;
};

std::unique_ptr<wbp::Solver> MakeBackend(const std::string& name) {
#ifdef WBP_BENCH_HAVE_IPOPT
  if (name == "ipopt (limited-memory)") {
    wbp::IpoptOptions options;
    options.hessian = "limited-memory";
    return std::make_unique<wbp::IpoptSolver>(options);
  }
#endif
  return wbp::MakeSolver(name);
}

Row Measure(const std::string& backend, int knots, int repeats) {
  Row row;
  row.backend = backend;
  row.knots = knots;
  std::vector<double> times;
  for (int r = 0; r < repeats; ++r) {
    wbp::testing::TestProblem test = wbp::testing::MakePendulumSwingUp(knots, 2.0);
    test.problem.Finalize();
    row.variables = test.problem.num_variables();
    row.constraints = test.problem.num_constraints();
    row.jacobian_nnz = static_cast<int>(test.problem.jacobian_rows().size());
    const wbp::SolveResult result = MakeBackend(backend)->Solve(test.problem);
    times.push_back(result.wall_seconds);
    row.status = wbp::ToString(result.status);
    row.iterations = result.iterations;
    row.cost = result.cost;
    if (result.wall_seconds > 2.0) break;
  }
  std::sort(times.begin(), times.end());
  row.seconds = times[times.size() / 2];
  return row;
}

struct ResolveRow {
  std::string backend;
  int knots = 0;
  std::string cold_status, warm_status;
  int cold_iterations = 0, warm_iterations = 0, primal_iterations = 0;
  double cold_seconds = 0.0, warm_seconds = 0.0, primal_seconds = 0.0;
  double cost_difference = 0.0;  ///< max |warm cost - cold cost| over the runs.
};

template <typename T>
T Median(std::vector<T> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

ResolveRow MeasureResolve(const std::string& backend, int knots, int repeats) {
  ResolveRow row;
  row.backend = backend;
  row.knots = knots;
  std::vector<int> cold_iterations, warm_iterations, primal_iterations;
  std::vector<double> cold_seconds, warm_seconds, primal_seconds;
  for (int r = 0; r < repeats; ++r) {
    wbp::testing::TestProblem first = wbp::testing::MakePendulumSwingUp(knots, 2.0);
    const wbp::SolveResult previous = MakeBackend(backend)->Solve(first.problem);
    wbp::testing::TestProblem cold_problem = wbp::testing::MakePendulumSwingUp(knots, 2.04);
    const wbp::SolveResult cold = MakeBackend(backend)->Solve(cold_problem.problem);
    wbp::testing::TestProblem warm_problem = wbp::testing::MakePendulumSwingUp(knots, 2.04);
    const wbp::SolveResult warm =
        MakeBackend(backend)->Solve(warm_problem.problem, wbp::WarmStart::FromResult(previous));
    wbp::testing::TestProblem primal_problem = wbp::testing::MakePendulumSwingUp(knots, 2.04);
    wbp::WarmStart primal_start;
    primal_start.x = previous.x;
    const wbp::SolveResult primal =
        MakeBackend(backend)->Solve(primal_problem.problem, primal_start);
    primal_iterations.push_back(primal.iterations);
    primal_seconds.push_back(primal.wall_seconds);
    row.cost_difference = std::max(row.cost_difference, std::abs(warm.cost - cold.cost));
    row.cold_status = wbp::ToString(cold.status);
    row.warm_status = wbp::ToString(warm.status);
    cold_iterations.push_back(cold.iterations);
    warm_iterations.push_back(warm.iterations);
    cold_seconds.push_back(cold.wall_seconds);
    warm_seconds.push_back(warm.wall_seconds);
    if (cold.wall_seconds + warm.wall_seconds + primal.wall_seconds > 4.0) break;
  }
  row.cold_iterations = Median(cold_iterations);
  row.warm_iterations = Median(warm_iterations);
  row.cold_seconds = Median(cold_seconds);
  row.warm_seconds = Median(warm_seconds);
  row.primal_iterations = Median(primal_iterations);
  row.primal_seconds = Median(primal_seconds);
  return row;
}

std::vector<int> ParseList(const std::string& text) {
  std::vector<int> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) values.push_back(std::stoi(item));
  return values;
}

void PrintSolveTable(const std::vector<std::string>& backends, const std::vector<int>& knot_counts,
                     int repeats, double slsqp_budget);

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> knot_counts = {10, 20, 50, 100, 200};
  int repeats = 3;
  double slsqp_budget = 30.0;
  std::vector<int> resolve_knots = {41, 101};
  bool resolve_only = false;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--knots") {
      knot_counts = ParseList(argv[i + 1]);
    } else if (flag == "--repeats") {
      repeats = std::max(1, std::atoi(argv[i + 1]));
    } else if (flag == "--resolve-knots") {
      resolve_knots = ParseList(argv[i + 1]);
    } else if (flag == "--resolve-only") {
      resolve_only = std::atoi(argv[i + 1]) != 0;
    } else if (flag == "--slsqp-budget") {
      slsqp_budget = std::atof(argv[i + 1]);
    } else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }

  std::vector<std::string> backends = wbp::AvailableSolvers();
#ifdef WBP_BENCH_HAVE_IPOPT
  backends.insert(std::find(backends.begin(), backends.end(), "ipopt") + 1,
                  "ipopt (limited-memory)");
#endif

  if (!resolve_only) PrintSolveTable(backends, knot_counts, repeats, slsqp_budget);

  std::printf(
      "\n| backend | N knots | cold status | cold iterations | cold time [s] | warm status | "
      "warm iterations | warm time [s] | x-only iterations | x-only time [s] | "
      "\\|cost warm - cold\\| |\n");
  std::printf("|---|---:|---|---:|---:|---|---:|---:|---:|---:|---:|\n");
  for (const std::string& backend : backends) {
    for (int knots : resolve_knots) {
      if (backend.find("slsqp") != std::string::npos && knots > 60) continue;  // dense, slow
      const ResolveRow row = MeasureResolve(backend, knots, repeats);
      std::printf("| %s | %d | %s | %d | %.4f | %s | %d | %.4f | %d | %.4f | %.1e |\n",
                  row.backend.c_str(), row.knots, row.cold_status.c_str(), row.cold_iterations,
                  row.cold_seconds, row.warm_status.c_str(), row.warm_iterations, row.warm_seconds,
                  row.primal_iterations, row.primal_seconds, row.cost_difference);
      std::fflush(stdout);
    }
  }
  return 0;
}

namespace {

void PrintSolveTable(const std::vector<std::string>& backends, const std::vector<int>& knot_counts,
                     int repeats, double slsqp_budget) {
  std::printf(
      "| backend | N knots | variables | rows | Jacobian nnz | status | iterations | "
      "time [s] | time / iteration [ms] | cost |\n");
  std::printf("|---|---:|---:|---:|---:|---|---:|---:|---:|---:|\n");
  for (const std::string& backend : backends) {
    const bool dense = backend.find("slsqp") != std::string::npos;
    double last_seconds = 0.0;
    int last_variables = 0;
    for (int knots : knot_counts) {
      const int variables = 3 * knots;
      if (dense && last_variables > 0) {
        const double ratio = static_cast<double>(variables) / last_variables;
        const double predicted = last_seconds * ratio * ratio * ratio;
        if (predicted > slsqp_budget) {
          std::printf("| %s | %d | %d | | | skipped (predicted %.0f s) | | | | |\n",
                      backend.c_str(), knots, variables, predicted);
          std::fflush(stdout);
          continue;
        }
      }
      const Row row = Measure(backend, knots, repeats);
      last_seconds = row.seconds;
      last_variables = row.variables;
      std::printf("| %s | %d | %d | %d | %d | %s | %d | %.4f | %.3f | %.4f |\n",
                  row.backend.c_str(), row.knots, row.variables, row.constraints, row.jacobian_nnz,
                  row.status.c_str(), row.iterations, row.seconds,
                  row.iterations > 0 ? 1e3 * row.seconds / row.iterations : 0.0, row.cost);
      std::fflush(stdout);
    }
  }
}

}  // namespace
