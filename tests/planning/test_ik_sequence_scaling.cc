// An IK sequence costs the same per sample at its end as at its start: a sample's problem
// carries only the earlier postures one of its terms reads (issue 13: SLSQP sequences grew
// superlinearly, 80 samples 32 s, because sample k held all k earlier postures as constant
// variables with their kinematics, and SLSQP's dense subproblem is cubic in the variables).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "constraints/constraint_registry.h"
#include "planning/ik_sequence.h"
#include "planning/ik_spec.h"
#include "solvers/solver.h"

namespace wbp {
namespace {

// `samples` postures of the bundled arm: the tool inside a box and pointing down, keeping the
// orientation of the first sample (a term relating every posture to posture 0).
std::string SequenceSpec(int samples, const std::string& solver) {
  std::string times;
  for (int k = 0; k < samples; ++k) {
    times += (k ? ", " : "") + std::to_string(static_cast<double>(k) / (samples - 1));
  }
  return "model: arm/arm6.urdf\nfixed_base: true\n"
         "nominal:\n  joints: {shoulder_pitch: 0.3, elbow: 1.2, wrist_pitch: 0.8}\n"
         "cost: {joints: 1}\nsamples: [" +
         times +
         "]\nconstraints:\n"
         "  - {type: position, name: box, frame: tool, lower: [0.45, -0.2, 0.3], "
         "upper: [0.55, 0.2, 0.4]}\n"
         "  - {type: gaze_direction, name: down, frame: tool, axis: [0, 0, 1], "
         "target_direction: [0, 0, -1], half_angle_deg: 2}\n"
         "  - {type: fixed_orientation, name: same, frame: tool}\n"
         "solver: {name: " +
         solver + ", feasibility_tolerance: 1.0e-7}\n";
}

const std::string kExamples = std::string(WBP_SOURCE_DIR) + "/examples/ik";

TEST(IkSequenceScaling, LaterSamplesKeepOnlyThePosturesTheirTermsRead) {
  const IkSpec spec = ParseIkSpec(SequenceSpec(20, "ceres"), "seq.yaml", kExamples);
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  std::vector<FixedPosture> fixed;
  for (int k = 0; k < 19; ++k) fixed.push_back(FixedPosture{spec.q_nominal, spec.samples[k], k});
  IkProblem last = BuildIkProblem(spec, registry, 19, fixed, spec.q_nominal);
  last.problem().Finalize();
  // The free posture and posture 0 (read by fixed_orientation); not the other 18.
  EXPECT_EQ(last.problem().num_variables(), 2 * spec.model->nq);
  EXPECT_EQ(last.problem().block_offset(last.q_block()), spec.model->nq);
}

// The solver's time per sample stays flat along the sequence (before: sample k's SLSQP
// subproblem held all k earlier postures). Problem building still grows with k (the entries
// are bound at every sample of their span before the fixed-only terms are dropped); that is
// not measured here (docs/reliability.md, "Not done").
TEST(IkSequenceScaling, SlsqpSolveTimeGrowsLinearly) {
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  const std::vector<std::string> available = AvailableSolvers();
  if (std::find(available.begin(), available.end(), "slsqp") == available.end()) {
    GTEST_SKIP() << "slsqp backend not built";
  }
  const auto solve_seconds = [&](int samples) {
    const IkSpec spec = ParseIkSpec(SequenceSpec(samples, "slsqp"), "seq.yaml", kExamples);
    auto solver = MakeSolver(spec.solver_name, spec.solver_options);
    const std::vector<IkSolution> solutions = SolveIkSequence(spec, registry, *solver);
    EXPECT_EQ(solutions.size(), spec.samples.size());
    double seconds = 0.0;
    for (const IkSolution& s : solutions) {
      EXPECT_TRUE(s.ok) << "sample " << s.knot;
      seconds += s.result.wall_seconds;
    }
    return seconds;
  };
  solve_seconds(10);  // warm-up (first-touch allocations, page faults)
  const double short_run = std::max(solve_seconds(10), 1e-4), long_run = solve_seconds(80);
  // 8 times the samples: linear means ~8x; the growth with all postures kept was 50-200x.
  // 24x leaves room for a loaded machine without letting superlinear growth pass.
  EXPECT_LT(long_run / short_run, 24.0)
      << "10 samples " << short_run << " s, 80 samples " << long_run << " s of solving";
}

}  // namespace
}  // namespace wbp
