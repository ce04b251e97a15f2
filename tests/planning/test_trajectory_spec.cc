// The trajectory spec reader (planning/trajectory_spec.h): the bundled walking trot parses into
// what it says, and bad fields are reported with file, line, field and what was expected.

#include <gtest/gtest.h>

#include <string>

#include "constraints/spec_error.h"
#include "planning/trajectory_spec.h"

namespace wbp {
namespace {

const std::string kDir = WBP_SOURCE_DIR "/examples/plans";

std::string Minimal(const std::string& extra) {
  return "model: ../../models/quadruped/quadruped.urdf\nknots: 5\nduration: 0.4\n" + extra;
}

// The message of the SpecError that parsing `text` throws ("" if none).
std::string ErrorOf(const std::string& text) {
  try {
    ParseTrajectorySpec(text, "trot.yaml", kDir);
  } catch (const SpecError& e) {
    return e.what();
  }
  return "";
}

TEST(TrajectorySpec, ReadsTheWalkingTrot) {
  const TrajectorySpec spec = LoadTrajectorySpec(kDir + "/quadruped_walking_trot.yaml");
  EXPECT_EQ(spec.num_knots, 21);
  EXPECT_DOUBLE_EQ(spec.duration, 0.3125);
  EXPECT_DOUBLE_EQ(spec.duration_min, 0.3125 * 0.9);
  EXPECT_DOUBLE_EQ(spec.duration_max, 0.3125 * 1.1);
  EXPECT_DOUBLE_EQ(spec.h_min, 0.3125 / 42);
  EXPECT_DOUBLE_EQ(spec.h_max, 2 * 0.3125 / 21);
  ASSERT_EQ(spec.contacts.size(), 4u);
  EXPECT_EQ(spec.contacts[0].name, "front_left");
  EXPECT_TRUE(spec.contacts[0].schedule[10]);
  EXPECT_FALSE(spec.contacts[0].schedule[11]);
  EXPECT_FALSE(spec.contacts[1].schedule[7]);
  EXPECT_TRUE(spec.contacts[1].schedule[8]);
  EXPECT_DOUBLE_EQ(*spec.contacts[0].clearance, 0.0);
  EXPECT_TRUE(spec.periodicity.enabled);
  EXPECT_DOUBLE_EQ(spec.periodicity.stride.x(), 0.125);
  EXPECT_TRUE(spec.periodicity.mirror);
  // The nominal moves with the commanded velocity.
  const Eigen::VectorXd q = spec.NominalAt(0.25);
  EXPECT_NEAR(q[0] - spec.q_nominal[0], 0.1, 1e-15);
  EXPECT_EQ(spec.solver_name, "ceres+ipopt");
}

TEST(TrajectorySpec, DefaultsAndFreeSchedules) {
  const TrajectorySpec spec = ParseTrajectorySpec(
      Minimal("contacts:\n  - {name: f, frame: front_left_foot_contact, surface: {type: plane},\n"
              "     schedule: free}\n"),
      "t.yaml", kDir);
  ASSERT_EQ(spec.contacts.size(), 1u);
  EXPECT_TRUE(spec.contacts[0].free_schedule);
  EXPECT_DOUBLE_EQ(spec.h_min, 0.4 / 10);
  EXPECT_DOUBLE_EQ(spec.duration_min, 0.4);
  EXPECT_EQ(spec.complementarity_eps.size(), 3u);
  EXPECT_TRUE(spec.variable_scaling);
}

TEST(TrajectorySpec, VariableScalingCanBeTurnedOff) {
  EXPECT_FALSE(ParseTrajectorySpec(Minimal("solver: {variable_scaling: false}\n"), "t.yaml", kDir)
                   .variable_scaling);
  EXPECT_EQ(
      ParseTrajectorySpec(Minimal("solver: {jacobian_regularization: 1e-4}\n"), "t.yaml", kDir)
          .solver_options.jacobian_regularization,
      1e-4);
  EXPECT_EQ(ParseTrajectorySpec(Minimal(""), "t.yaml", kDir).solver_options.jacobian_regularization,
            1e-8);  // IPOPT's own default
  EXPECT_NE(ErrorOf(Minimal("solver: {jacobian_regularization: -1}\n"))
                .find("jacobian_regularization must be >= 0"),
            std::string::npos)
      << ErrorOf(Minimal("solver: {jacobian_regularization: -1}\n"));
  // The re-plan's Newton step: 20 iterations by default, 0 turns it off, a count or an error.
  EXPECT_EQ(
      ParseTrajectorySpec(Minimal(""), "t.yaml", kDir).solver_options.warm_start_newton_iterations,
      20);
  EXPECT_EQ(
      ParseTrajectorySpec(Minimal("solver: {warm_start_newton_iterations: 0}\n"), "t.yaml", kDir)
          .solver_options.warm_start_newton_iterations,
      0);
  for (const char* bad : {"-1", "2.5", "many"}) {
    const std::string error =
        ErrorOf(Minimal(std::string("solver: {warm_start_newton_iterations: ") + bad + "}\n"));
    EXPECT_NE(error.find("solver.warm_start_newton_iterations: expected"), std::string::npos)
        << error;
  }
  EXPECT_EQ(ParseTrajectorySpec(Minimal("solver: {ipopt_linear_solver: mumps}\n"), "t.yaml", kDir)
                .solver_options.ipopt_linear_solver,
            "mumps");
  EXPECT_EQ(ParseTrajectorySpec(Minimal(""), "t.yaml", kDir).solver_options.ipopt_linear_solver,
            "ldl");
  EXPECT_NE(ErrorOf(Minimal("solver: {ipopt_linear_solver: cholesky}\n"))
                .find("trot.yaml:4: solver: ipopt_linear_solver must be \"ldl\""),
            std::string::npos)
      << ErrorOf(Minimal("solver: {ipopt_linear_solver: cholesky}\n"));
  EXPECT_NE(ErrorOf(Minimal("solver: {variable_scaling: maybe}\n"))
                .find("trot.yaml:4: solver.variable_scaling: expected true or false"),
            std::string::npos);
}

TEST(TrajectorySpec, BadFieldsNameFileLineAndField) {
  EXPECT_NE(ErrorOf(Minimal("velocty: [1, 0, 0]\n")).find("trot.yaml:4: velocty: unknown field"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Minimal("contacts:\n  - {name: f, frame: front_left_fot, surface: {}}\n"))
                .find("contacts[0].frame"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Minimal("contacts:\n  - {name: f, frame: front_left_foot_contact,\n"
                            "     surface: {type: plane}, schedule: [[0, 9]]}\n"))
                .find("contacts[0].schedule[0]: expected integer knots 0 <= first <= last <= 4"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Minimal("contacts:\n  - {name: f, frame: front_left_foot_contact,\n"
                            "     surface: {type: plane}, friction: {mu: 0}}\n"))
                .find("contacts[0].friction.mu: must be > 0"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Minimal("time_step: {min: 0.2, max: 0.3}\n")).find("time_step: no time steps"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Minimal("solver: {name: snopt}\n")).find("unknown solver 'snopt'"),
            std::string::npos);
  EXPECT_NE(
      ErrorOf("model: ../../models/quadruped/quadruped.urdf\nduration: 1\n").find("knots: missing"),
      std::string::npos);
  EXPECT_NE(ErrorOf(Minimal("contacts:\n  - {name: f, frame: front_left_foot_contact,\n"
                            "     surface: {type: bar, end_a: [0, 0, 0], end_b: [1, 0, 0]}}\n"))
                .find("needs a plane"),
            std::string::npos);
  EXPECT_NE(ErrorOf(Minimal("knots: [")).find("malformed YAML"), std::string::npos);
  // Torsional friction bounds a torque, which only a surface contact has.
  EXPECT_NE(ErrorOf(Minimal("contacts:\n  - {name: f, frame: front_left_foot_contact,\n"
                            "     surface: {type: plane}, friction: {mu: 1, torsion: 0.05}}\n"))
                .find("contacts[0].friction.torsion: only a surface contact has a torque to "
                      "bound (this one is a point contact)"),
            std::string::npos);
}

}  // namespace
}  // namespace wbp
