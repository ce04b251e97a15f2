#include "tests/constraints/trajectory/trajectory_test_support.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <random>

#include "constraints/constraint_registry.h"
#include "core/kinematics/configuration.h"
#include "core/model/urdf_loader.h"

namespace wbp::testing {

std::shared_ptr<const Model> Quadruped() {
  static const std::shared_ptr<const Model> model = []() -> std::shared_ptr<const Model> {
    const std::string path = std::string(WBP_SOURCE_DIR) + "/models/quadruped/quadruped.urdf";
    if (!std::ifstream(path).good()) return nullptr;
    std::vector<std::string> warnings;
    return std::make_shared<const Model>(LoadUrdfModel(path, {}, &warnings));
  }();
  return model;
}

TrajectoryLayout HumanoidLayout() {
  TrajectoryLayout layout;
  layout.times = {0.0, 0.1, 0.2};
  layout.contacts = {{"left_foot", 4, true, {true, true, true}},
                     {"right_hand", 1, false, {false, true, true}}};
  return layout;
}

TrajectoryLayout QuadrupedLayout() {
  TrajectoryLayout layout;
  layout.times = {0.0, 0.1, 0.2, 0.3};
  layout.contacts = {{"front_left", 1, false, {true, true, false, false}},
                     {"front_right", 1, false, {false, false, true, true}},
                     {"hind_left", 1, false, {true, true, true, true}},
                     {"hind_right", 1, false, {false, true, true, false}}};
  return layout;
}

std::unique_ptr<TrajectoryFixture> MakeFixture(std::shared_ptr<const Model> model,
                                               const TrajectoryLayout& layout) {
  auto fixture = std::make_unique<TrajectoryFixture>();
  fixture->model = model;
  fixture->blocks = AddTrajectoryBlocks(fixture->problem, model, layout);
  return fixture;
}

void BuildEntry(TrajectoryFixture& fixture, const std::string& yaml) {
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  SpecContext context;
  context.model = fixture.model;
  context.file = "test.yaml";
  registry.Build(YAML::Load(yaml), context, fixture.blocks.knots, fixture.problem);
}

std::string Example(const std::string& type) {
  ConstraintRegistry registry;
  RegisterBuiltinConstraints(registry);
  return registry.Get(type).example_yaml;
}

namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string Role(const std::string& block_name) {
  const size_t at = block_name.rfind('@');
  return at == std::string::npos ? block_name : block_name.substr(0, at);
}

}  // namespace

Eigen::VectorXd RandomTrajectoryPoint(TrajectoryFixture& fixture, unsigned seed) {
  fixture.problem.Finalize();
  const Problem& problem = fixture.problem;
  const Model& model = *fixture.model;
  const double weight = model.total_mass * model.gravity_W.norm();
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> positive(0.3, 1.0);
  Eigen::VectorXd x = problem.x_initial();
  for (int b = 0; b < problem.num_blocks(); ++b) {
    const VariableBlock& block = problem.block(b);
    const std::string role = Role(block.name);
    const int offset = problem.block_offset(b);
    const int n = block.size();
    if (role == "q") {
      Eigen::VectorXd q = RandomConfiguration(model, seed * 131 + b);
      const Eigen::Vector3d w(unit(rng), unit(rng), unit(rng));
      const Eigen::Quaterniond r(
          Eigen::AngleAxisd(0.8 * w.norm() / std::sqrt(3.0), w.normalized()));
      q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
      x.segment(offset, n) = q;
    } else if (EndsWith(role, "/points")) {
      for (int i = 0; i < n; i += 3) {
        x.segment<3>(offset + i) << 0.5 * unit(rng), 0.5 * unit(rng), 0.05 * unit(rng);
      }
    } else if (EndsWith(role, "/force")) {
      x.segment<3>(offset) << 0.1 * weight * unit(rng), 0.1 * weight * unit(rng),
          0.25 * weight * positive(rng);
    } else if (EndsWith(role, "/torque")) {
      for (int i = 0; i < 3; ++i) x[offset + i] = 0.05 * weight * unit(rng);
    } else if (block.lower.size() == n && (block.lower.array() == 0.0).all() &&
               !block.upper.allFinite()) {
      for (int i = 0; i < n; ++i) x[offset + i] = 0.25 * weight * positive(rng);
    } else if (role == "h") {
      x[offset] = 0.05 + 0.05 * positive(rng);
    } else {
      for (int i = 0; i < n; ++i) x[offset + i] = unit(rng);
    }
  }
  return x;
}

void SetBlock(const Problem& problem, const std::string& name, const Eigen::VectorXd& value,
              Eigen::VectorXd& x) {
  const BlockId id = problem.GetBlockId(name);
  x.segment(problem.block_offset(id), value.size()) = value;
}

}  // namespace wbp::testing
