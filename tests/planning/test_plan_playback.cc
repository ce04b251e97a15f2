// Playback (q(t) between knots, consistent with backward Euler) and the CSV export of a plan.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/kinematics/configuration.h"
#include "planning/plan_csv.h"
#include "planning/plan_playback.h"
#include "tests/planning/synthetic_plans.h"

namespace wbp {
namespace {

namespace fs = std::filesystem;

TEST(PlanPlayback, FollowsBackwardEulerBetweenKnots) {
  const testing::SyntheticPlan s = testing::FlyingHumanoid();
  const Model& model = *s.model;
  const Plan& plan = s.plan;
  Eigen::VectorXd q(model.nq);
  for (int k = 0; k < plan.num_knots(); ++k) {
    InterpolateConfiguration(model, plan, plan.knots[k].t, q);
    EXPECT_LT((q - plan.knots[k].q).cwiseAbs().maxCoeff(), 1e-12) << "knot " << k;
  }
  // The base moves at the constant v[k] on each interval: its position is linear in t there,
  // and the orientation (no angular velocity) stays the same.
  for (int k = 1; k < plan.num_knots(); ++k) {
    const double a = 0.3;
    const double t = plan.knots[k - 1].t + a * plan.knots[k].h;
    InterpolateConfiguration(model, plan, t, q);
    const Eigen::Vector3d expected =
        (1 - a) * plan.knots[k - 1].q.head<3>() + a * plan.knots[k].q.head<3>();
    EXPECT_LT((q.head<3>() - expected).norm(), 1e-12) << "interval " << k;
    EXPECT_LT((q.tail(model.nq - 3) - plan.knots[k].q.tail(model.nq - 3)).norm(), 1e-15);
  }
  InterpolateConfiguration(model, plan, -1.0, q);
  EXPECT_EQ(q, plan.knots.front().q);
  InterpolateConfiguration(model, plan, 99.0, q);
  EXPECT_EQ(q, plan.knots.back().q);
  Eigen::VectorXd wrong(model.nq - 1);
  EXPECT_THROW(InterpolateConfiguration(model, plan, 0.1, wrong), std::invalid_argument);
}

TEST(PlanPlayback, JointMotionIsIntegratedNotBlended) {
  // A knot whose velocity rotates the base: playback rotates along exp(w t), so halfway the
  // orientation is the half rotation, not a blend of quaternions.
  testing::SyntheticPlan s = testing::StandingQuadruped();
  const Model& model = *s.model;
  Plan& plan = s.plan;
  plan.knots[2].v.setZero();
  plan.knots[2].v[2] = 1.0;  // yaw rate about the base z axis, rad/s
  Integrate(model, plan.knots[1].q, plan.knots[2].v, plan.knots[2].h, plan.knots[2].q);
  Eigen::VectorXd q(model.nq), half(model.nq);
  InterpolateConfiguration(model, plan, plan.knots[1].t + 0.5 * plan.knots[2].h, q);
  Integrate(model, plan.knots[1].q, plan.knots[2].v, 0.5 * plan.knots[2].h, half);
  EXPECT_LT((q - half).norm(), 1e-15);
  const Eigen::Quaterniond R(q[3], q[4], q[5], q[6]);
  EXPECT_NEAR(2.0 * std::atan2(R.z(), R.w()), 0.5 * plan.knots[2].h, 1e-12);
}

std::vector<std::vector<std::string>> ReadCsv(const fs::path& path) {
  std::ifstream file(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(file, line)) {
    std::vector<std::string> cells;
    std::stringstream cellstream(line);
    std::string cell;
    while (std::getline(cellstream, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(PlanCsv, OneFilePerQuantity) {
  const testing::SyntheticPlan s = testing::StandingQuadruped();
  const Plan& plan = s.plan;
  const fs::path dir = fs::temp_directory_path() / ("wbp_plan_csv_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::vector<std::string> written = ExportPlanCsv(plan, (dir / "out").string());
  EXPECT_EQ(written.size(), 5u + plan.contacts.size());
  const auto q = ReadCsv(dir / "out" / "q.csv");
  ASSERT_EQ(q.size(), 1u + plan.knots.size());
  ASSERT_EQ(q[0].size(), 1u + plan.q_names.size());
  EXPECT_EQ(q[0][0], "t");
  EXPECT_EQ(q[0][1], "base_x");
  EXPECT_EQ(q[0][8], plan.q_names[7]);
  for (int k = 0; k < plan.num_knots(); ++k) {
    EXPECT_EQ(std::stod(q[k + 1][0]), plan.knots[k].t);
    for (int i = 0; i < s.model->nq; ++i) EXPECT_EQ(std::stod(q[k + 1][i + 1]), plan.knots[k].q[i]);
  }
  const auto com = ReadCsv(dir / "out" / "com.csv");
  EXPECT_EQ(com[0].size(), 10u);
  EXPECT_EQ(std::stod(com[3][3]), plan.knots[2].com.z());
  const auto foot = ReadCsv(dir / "out" / "contact_front_left.csv");
  ASSERT_EQ(foot.size(), 1u + plan.knots.size());
  EXPECT_EQ(foot[0],
            (std::vector<std::string>{"t", "active", "force_x", "force_y", "force_z", "torque_x",
                                      "torque_y", "torque_z", "point0_x", "point0_y", "point0_z"}));
  EXPECT_EQ(foot[2][1], "1");
  EXPECT_EQ(std::stod(foot[2][4]), plan.knots[1].contacts[0].force_W.z());
  for (const char* name : {"v.csv", "time.csv", "momentum.csv"}) {
    EXPECT_EQ(ReadCsv(dir / "out" / name).size(), 1u + plan.knots.size()) << name;
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace wbp
