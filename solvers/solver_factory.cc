// MakeSolver and AvailableSolvers (declared in solvers/solver.h): the built-in backends,
// registered explicitly here (no static self-registration, see docs/solvers.md).
#include <sstream>
#include <stdexcept>
#include <utility>

#include "solvers/pipeline_solver.h"
#include "solvers/solver.h"
#ifdef WBP_HAVE_NLOPT
#include "solvers/nlopt/slsqp_solver.h"
#endif
#ifdef WBP_HAVE_IPOPT
#include "solvers/ipopt/ipopt_solver.h"
#endif
#ifdef WBP_HAVE_CERES
#include "solvers/ceres/ceres_feasibility_solver.h"
#endif

namespace wbp {
namespace {

/// Stands in for a backend disabled at build time: every Solve reports kNotBuilt.
class NotBuiltSolver : public Solver {
 public:
  NotBuiltSolver(std::string name, std::string cmake_option)
      : name_(std::move(name)), cmake_option_(std::move(cmake_option)) {}
  std::string name() const override { return name_; }

 protected:
  SolveResult DoSolve(Problem& problem, const WarmStart& start,
                      const SolveLimits& limits) override {
    SolveResult result;
    result.status = SolveStatus::kNotBuilt;
    result.solver = name_;
    result.message = name_ + ": solver \"" + name_ +
                     "\" is not built into this wbp: configure with -D" + cmake_option_ +
                     "=ON (and its Debian package installed) and rebuild";
    return result;
  }

 private:
  std::string name_;
  std::string cmake_option_;
};

template <typename Options>
Options WithCommon(const CommonSolverOptions& common) {
  Options options;
  static_cast<CommonSolverOptions&>(options) = common;
  return options;
}

std::unique_ptr<Solver> MakeSlsqp(const CommonSolverOptions& common) {
#ifdef WBP_HAVE_NLOPT
  return std::make_unique<SlsqpSolver>(WithCommon<SlsqpOptions>(common));
#else
  return std::make_unique<NotBuiltSolver>("slsqp", "WBP_WITH_NLOPT");
#endif
}

std::unique_ptr<Solver> MakeIpopt(const CommonSolverOptions& common) {
#ifdef WBP_HAVE_IPOPT
  return std::make_unique<IpoptSolver>(WithCommon<IpoptOptions>(common));
#else
  return std::make_unique<NotBuiltSolver>("ipopt", "WBP_WITH_IPOPT");
#endif
}

std::unique_ptr<Solver> MakeCeres(const CommonSolverOptions& common) {
#ifdef WBP_HAVE_CERES
  return std::make_unique<CeresFeasibilitySolver>(WithCommon<CeresFeasibilityOptions>(common));
#else
  return std::make_unique<NotBuiltSolver>("ceres", "WBP_WITH_CERES");
#endif
}

// The Ceres stage of a pipeline (a warm start for the optimizer) stops once a successful step
// gains less than this share of its cost (Ceres' function_tolerance). Converging to a feasible
// point, Gauss-Newton gains far more per step; what it cuts off is the slow, linearly
// converging tail toward an infeasible local minimiser of the violation, where the stage
// ended on all 11 quadruped and humanoid example plans (docs/solvers.md "Pipeline").
constexpr double kFeasibilityStageFunctionTolerance = 1e-2;

std::unique_ptr<Solver> MakeCeresStage(const CommonSolverOptions& common) {
#ifdef WBP_HAVE_CERES
  CeresFeasibilityOptions options = WithCommon<CeresFeasibilityOptions>(common);
  options.function_tolerance = kFeasibilityStageFunctionTolerance;
  return std::make_unique<CeresFeasibilitySolver>(options);
#else
  return MakeCeres(common);
#endif
}

const char* const kKnownSolvers[] = {"slsqp", "ipopt", "ceres", "ceres+slsqp", "ceres+ipopt"};

}  // namespace

std::vector<std::string> AvailableSolvers() {
  std::vector<std::string> names;
#ifdef WBP_HAVE_NLOPT
  names.push_back("slsqp");
#endif
#ifdef WBP_HAVE_IPOPT
  names.push_back("ipopt");
#endif
#ifdef WBP_HAVE_CERES
  names.push_back("ceres");
#if defined(WBP_HAVE_NLOPT)
  names.push_back("ceres+slsqp");
#endif
#if defined(WBP_HAVE_IPOPT)
  names.push_back("ceres+ipopt");
#endif
#endif
  return names;
}

std::unique_ptr<Solver> MakeSolver(const std::string& name, const CommonSolverOptions& common) {
  if (name == "slsqp") return MakeSlsqp(common);
  if (name == "ipopt") return MakeIpopt(common);
  if (name == "ceres") return MakeCeres(common);
  if (name == "ceres+slsqp")
    return std::make_unique<PipelineSolver>(MakeCeresStage(common), MakeSlsqp(common),
                                            common.max_seconds);
  if (name == "ceres+ipopt")
    return std::make_unique<PipelineSolver>(MakeCeresStage(common), MakeIpopt(common),
                                            common.max_seconds);
  std::ostringstream message;
  message << "MakeSolver: unknown solver \"" << name << "\"; known solvers:";
  for (const char* known : kKnownSolvers) message << " \"" << known << "\"";
  message << " (built here:";
  for (const std::string& built : AvailableSolvers()) message << " " << built;
  message << ")";
  throw std::invalid_argument(message.str());
}

}  // namespace wbp
