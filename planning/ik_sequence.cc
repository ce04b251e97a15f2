#include "planning/ik_sequence.h"

#include <algorithm>

namespace wbp {

IkSolution SolveIk(IkProblem& problem, Solver& solver, double tolerance) {
  IkSolution solution;
  solution.time = problem.options().time;
  solution.knot = problem.options().knot;
  solution.tolerance = tolerance;
  Problem& nlp = problem.problem();
  if (!nlp.finalized()) nlp.Finalize();
  solution.result = solver.Solve(nlp);
  const Eigen::VectorXd x = solution.result.x.size() == nlp.num_variables()
                                ? solution.result.x
                                : Eigen::VectorXd(nlp.x_initial());
  solution.q = problem.ExtractPosture(x);
  solution.violations = ConstraintViolations(nlp, x);
  double worst = 0.0;
  for (const ConstraintViolation& v : solution.violations) worst = std::max(worst, v.max_violation);
  solution.ok = solution.result.ok() && worst <= tolerance;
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
  IkProblem problem(spec.model, std::move(options));
  problem.AddConstraints(registry, spec.constraints, spec.context());
  return problem;
}

std::vector<IkSolution> SolveIkSequence(const IkSpec& spec, const ConstraintRegistry& registry,
                                        Solver& solver) {
  std::vector<IkSolution> solutions;
  std::vector<FixedPosture> fixed;
  Eigen::VectorXd seed = spec.q_seed;
  for (int k = 0; k < static_cast<int>(spec.samples.size()); ++k) {
    IkProblem problem = BuildIkProblem(spec, registry, k, fixed, seed);
    solutions.push_back(SolveIk(problem, solver, spec.solver_options.feasibility_tolerance));
    if (!solutions.back().ok) break;
    seed = solutions.back().q;
    fixed.push_back(FixedPosture{seed, spec.samples[k], k});
  }
  return solutions;
}

}  // namespace wbp
