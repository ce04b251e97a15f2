#include "planning/ik_sequence.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "planning/close_collision_pairs.h"

namespace wbp {

namespace {

// The seed of restart r: joints moved by up to r * perturbation, clamped into the bounds.
Eigen::VectorXd RestartSeed(const IkProblem& problem, const IkRestartOptions& options, int r) {
  const Problem& nlp = problem.problem();
  const int offset = nlp.block_offset(problem.q_block());
  Eigen::VectorXd x = nlp.x_initial();
  std::mt19937 rng(options.random_seed + static_cast<unsigned>(r));
  const double amplitude = r * options.perturbation;
  std::uniform_real_distribution<double> offset_distribution(-amplitude, amplitude);
  for (const Body& body : problem.model().bodies) {
    if (body.idx_q < 0 || body.joint_type == JointType::kFloating) continue;
    const int i = offset + body.idx_q;
    x[i] = std::clamp(x[i] + offset_distribution(rng), nlp.x_lower()[i], nlp.x_upper()[i]);
  }
  return x;
}

}  // namespace

IkSolution SolveIk(IkProblem& problem, Solver& solver, double tolerance,
                   const IkRestartOptions& restarts, const IkSpec* spec) {
  IkSolution solution;
  solution.time = problem.options().time;
  solution.knot = problem.options().knot;
  solution.tolerance = tolerance;
  Problem& nlp = problem.problem();
  if (!nlp.finalized()) nlp.Finalize();
  double seconds = 0.0;
  int iterations = 0, evaluations = 0;
  // One deadline for the first attempt and every restart.
  const SolveLimits limits = std::isfinite(restarts.max_seconds)
                                 ? SolveLimits::WithinSeconds(restarts.max_seconds)
                                 : SolveLimits{};
  for (int attempt = 0; attempt <= restarts.max_restarts; ++attempt) {
    WarmStart start;
    start.x =
        attempt == 0 ? Eigen::VectorXd(nlp.x_initial()) : RestartSeed(problem, restarts, attempt);
    solution.result = solver.Solve(nlp, start, limits);
    seconds += solution.result.wall_seconds;
    iterations += solution.result.iterations;
    evaluations += solution.result.function_evaluations;
    const Eigen::VectorXd x = solution.result.x.size() == nlp.num_variables()
                                  ? solution.result.x
                                  : Eigen::VectorXd(nlp.x_initial());
    solution.q = problem.ExtractPosture(x);
    solution.violations = ConstraintViolations(nlp, x);
    double worst = 0.0;
    for (const ConstraintViolation& v : solution.violations) {
      worst = std::max(worst, v.max_violation);
    }
    solution.ok = solution.result.ok() && worst <= tolerance;
    if (spec) {
      solution.check = CheckIkPosture(*spec, solution.q, solution.knot);
      solution.independently_checked = true;
      solution.ok = solution.ok && solution.check.worst() <= tolerance;
    }
    solution.attempts = attempt + 1;
    if (solution.ok || solution.result.status == SolveStatus::kTimeLimit) break;
  }
  solution.result.wall_seconds = seconds;
  solution.result.iterations = iterations;
  solution.result.function_evaluations = evaluations;
  return solution;
}

IkProblem BuildIkProblem(const IkSpec& spec, const ConstraintRegistry& registry, int sample,
                         const std::vector<FixedPosture>& fixed, const Eigen::VectorXd& seed) {
  IkProblemOptions options;
  options.cost.q_nominal = spec.q_nominal;
  options.cost.weights = spec.cost_weights;
  options.seed = seed;
  options.joint_limits = spec.joint_limits;
  options.time = spec.samples.at(sample);
  options.knot = sample;
  options.fixed = fixed;
  options.sequence_times = spec.samples;
  IkProblem problem(spec.model, std::move(options));
  problem.AddConstraints(registry, spec.constraints, spec.context());
  return problem;
}

std::vector<IkSolution> SolveIkSequence(const IkSpec& spec, const ConstraintRegistry& registry,
                                        Solver& solver,
                                        const std::function<void(const std::string&)>& warn) {
  std::vector<IkSolution> solutions;
  std::vector<FixedPosture> fixed;
  Eigen::VectorXd seed = spec.q_seed;
  IkRestartOptions restarts = spec.restarts;
  restarts.max_seconds = spec.solver_options.max_seconds;  // per sample, restarts included
  for (int k = 0; k < static_cast<int>(spec.samples.size()); ++k) {
    IkProblem problem = BuildIkProblem(spec, registry, k, fixed, seed);
    if (k == 0 && warn) {
      const std::vector<CloseCollisionPair> close =
          CloseCollisionPairs(*spec.model, RobotCollisionPairs(problem.problem()), spec.q_nominal);
      if (!close.empty()) warn(CloseCollisionPairsWarning(close, "nominal"));
    }
    solutions.push_back(
        SolveIk(problem, solver, spec.solver_options.feasibility_tolerance, restarts, &spec));
    if (!solutions.back().ok) break;
    seed = solutions.back().q;
    fixed.push_back(FixedPosture{seed, spec.samples[k], k});
  }
  return solutions;
}

}  // namespace wbp
