#pragma once
/// @file
/// The IPOPT interior-point backend (COIN-OR IPOPT 3.11; MUMPS or wbp's LDL^T as the linear
/// solver, CommonSolverOptions::ipopt_linear_solver). IPOPT headers stay inside
/// ipopt_solver.cc; this header only needs wbp types.

#include <string>

#include "solvers/solver.h"

namespace wbp {

/// Options of the IPOPT backend (on top of the common ones).
struct IpoptOptions : CommonSolverOptions {
  /// "exact" (the problem's Lagrangian Hessian; every term must provide it), "limited-memory"
  /// (IPOPT's L-BFGS approximation) or "auto" (exact when problem.has_exact_hessian()).
  std::string hessian = "auto";
  /// IPOPT's print_level, 0 (silent, the default) to 12.
  int print_level = 0;
  /// IPOPT's mu_strategy: "monotone" or "adaptive".
  std::string mu_strategy = "monotone";
  /// Memory of the limited-memory Hessian approximation (IPOPT's limited_memory_max_history).
  int limited_memory_history = 6;
  /// Bounds with |value| >= this are infinite for IPOPT (its nlp_lower/upper_bound_inf).
  double infinite_bound = 1e19;
  /// Used only for a primal-dual warm start (WarmStart with multipliers), which turns on
  /// IPOPT's warm_start_init_point: how far x and the slacks are pushed inside their bounds
  /// (IPOPT's warm_start_bound_push, _bound_frac, _slack_bound_push and _slack_bound_frac),
  /// the least value of a bound multiplier (warm_start_mult_bound_push), and the initial
  /// barrier parameter (mu_init). IPOPT's own defaults (1e-3, 1e-3, 0.1) suit a start far from
  /// the answer; these suit a start near it (a re-plan after a small change). Measured on seven
  /// gaits (six quadruped gaits and the humanoid run) re-planned from their own plans after
  /// -10 %, 0 and +10 % of their velocity and stride: 524 IPOPT iterations in all with these,
  /// 723 with the earlier mu_init 1e-4; pushes of 1e-2 took 540 (fewer at +-10 %, more at 0)
  /// (docs/benchmarks.md, "Re-planning with the plan's own time steps").
  double warm_start_bound_push = 1e-6;
  double warm_start_mult_bound_push = 1e-6;
  double warm_start_mu_init = 1e-5;
  /// IPOPT's mu_init for a primal-only start that is near a solution (WarmStart::near_solution
  /// without multipliers), e.g. `wbp plan --warm-start` from a plan without multipliers or of
  /// another knot count. IPOPT's default 0.1 first pulls such a start back into the interior;
  /// the same seven re-plans from x alone took 424 iterations at 1e-5 against 529 at 1e-3
  /// (docs/benchmarks.md). A cold start keeps 0.1 (smaller values cost iterations there). 0:
  /// IPOPT's default also for near starts.
  double primal_warm_start_mu_init = 1e-5;
  /// IPOPT relaxes every variable bound and inequality side by this times max(1, |bound|)
  /// before it starts (its bound_relax_factor). wbp keeps IPOPT's final point as it is
  /// (honor_original_bounds "no", IPOPT 3.14's default): its rows hold to IPOPT's tolerance and
  /// a variable at a bound may lie outside it by the relaxation. IPOPT 3.11's default, projecting
  /// the point back into the bounds, moved every row by its sensitivity to the projected
  /// variables times the relaxation, a violation IPOPT never saw: the walking trot's time steps
  /// sat 9e-9 s outside their bounds and the projection left its CoM velocity rows 1.2e-7 m/s off
  /// (|r''| ~ 12 m/s^2), the bound's 7.8e-7, 78 % of the default tolerance, while IPOPT's own
  /// violation was 3e-16. Negative (the default): 1e-2 times feasibility_tolerance, at most
  /// IPOPT's 1e-8 (so 1e-8 at the default tolerance 1e-6), which keeps bounds of magnitude up to
  /// 100 within the tolerance. 0: no relaxation.
  double bound_relax_factor = -1.0;

  /// The bound_relax_factor IPOPT gets: the option, or its default for the tolerance.
  double EffectiveBoundRelaxFactor() const;

  /// Fills `error` and returns false if an option (common or IPOPT's) is out of range.
  bool Validate(std::string* error) const;
};

/// Solves a Problem with IPOPT. One IpoptApplication is created per Solve, so one IpoptSolver
/// may be reused, and two instances may solve in two threads at once (the MUMPS calls, or the
/// whole solve where that cannot be guaranteed, are serialised by a process-wide mutex: see
/// solvers/ipopt/mumps_guard.h and docs/solvers.md). Unit quaternions of the problem get an
/// extra equality row |q|^2 - 1 = 0 (UnitQuaternionRows, with its exact Hessian).
/// Multipliers: IPOPT's final lambda, z_L and z_U (MultiplierSource::kSolver). Warm start:
/// x always; with multipliers, IPOPT's warm_start_init_point from the given lambda, z_L, z_U.
class IpoptSolver : public Solver {
 public:
  /// With default options.
  IpoptSolver();
  explicit IpoptSolver(IpoptOptions options);
  std::string name() const override { return "ipopt"; }
  const IpoptOptions& options() const { return options_; }
  IpoptOptions& mutable_options() { return options_; }

 protected:
  SolveResult DoSolve(Problem& problem, const WarmStart& start, const SolveLimits& limits) override;

 private:
  IpoptOptions options_;
};

}  // namespace wbp
