// An IK sample's problem carries only the earlier postures one of its terms reads (issue 13:
// SLSQP sequences grew superlinearly, 80 samples 32 s, because sample k held all k earlier
// postures as constant variables with their kinematics, and SLSQP's dense subproblem is cubic
// in the variables).
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace wbp
