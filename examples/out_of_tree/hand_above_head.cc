// Out-of-tree use of wbp: a custom constraint written against the installed headers, added to a
// Problem directly in C++ (no registry), solved with SLSQP.
//
// HandAboveHeadConstraint: the left hand's grasp frame is at least `clearance` (m) above the
// head camera frame: g = z(l_hand_grasp) - z(head_camera) >= clearance, with the exact
// Jacobian from the point Jacobians of the shared posture kinematics.
//
// Usage: hand_above_head <humanoid.urdf>. Prints "ok clearance <metres>" on success.

#include <iostream>
#include <limits>
#include <memory>

#include "constraints/posture_constraint.h"
#include "constraints/posture_kinematics.h"
#include "core/kinematics/kinematics.h"
#include "core/model/urdf_loader.h"
#include "core/nlp/problem.h"
#include "solvers/solver.h"

namespace {

class HandAboveHeadConstraint : public wbp::PostureConstraint {
 public:
  HandAboveHeadConstraint(std::shared_ptr<const wbp::Model> model, double clearance)
      : PostureConstraint("hand_above_head", model, 1),
        hand_(this->model().GetFrame("l_hand_grasp")),
        head_(this->model().GetFrame("head_camera")) {
    SetRowBounds(Eigen::VectorXd::Constant(1, clearance),
                 Eigen::VectorXd::Constant(1, std::numeric_limits<double>::infinity()));
    SetRowNames({"hand_above_head.dz"});
  }

 protected:
  // Per-binding scratch space: the two point Jacobians, sized once.
  struct Workspace : wbp::TermData {
    Eigen::Matrix3Xd J_hand, J_head;
  };
  std::unique_ptr<wbp::TermData> CreateWorkspace() const override {
    auto workspace = std::make_unique<Workspace>();
    workspace->J_hand = workspace->J_head = Eigen::Matrix3Xd::Zero(3, model().nv);
    return workspace;
  }
  void EvaluateTangentIn(const wbp::PostureKinematics& k, wbp::TermData* workspace,
                         Eigen::Ref<Eigen::VectorXd> g, Eigen::MatrixXd* J_tangent) const override {
    g[0] = wbp::FramePose(k.model(), k.data(), hand_).translation().z() -
           wbp::FramePose(k.model(), k.data(), head_).translation().z();
    if (!J_tangent) return;
    Workspace& w = *static_cast<Workspace*>(workspace);
    wbp::PointJacobian(k.model(), k.data(), hand_, Eigen::Vector3d::Zero(), w.J_hand);
    wbp::PointJacobian(k.model(), k.data(), head_, Eigen::Vector3d::Zero(), w.J_head);
    J_tangent->row(0) = w.J_hand.row(2) - w.J_head.row(2);
  }

 private:
  int hand_;
  int head_;
};

// |q - q0|^2 on the q block.
class StayClose : public wbp::CostTerm {
 public:
  explicit StayClose(Eigen::VectorXd q0) : CostTerm("stay_close"), q0_(std::move(q0)) {}
  std::vector<int> block_sizes() const override { return {static_cast<int>(q0_.size())}; }
  double Evaluate(const wbp::TermContext& x, const wbp::BlockOutputs* gradient) const override {
    if (gradient) (*gradient)[0] = 2.0 * (x[0] - q0_);
    return (x[0] - q0_).squaredNorm();
  }

 private:
  Eigen::VectorXd q0_;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: hand_above_head <humanoid.urdf>\n";
    return 2;
  }
  try {
    auto model = std::make_shared<const wbp::Model>(wbp::LoadUrdfModel(argv[1]));
    const Eigen::VectorXd q0 = model->NeutralConfiguration();
    wbp::Problem problem;
    wbp::VariableBlock block = wbp::VariableBlock::Free("q", model->nq, q0);
    block.unit_quaternions = {3};
    const wbp::BlockId q = problem.AddVariableBlock(block);
    auto kinematics = std::make_shared<wbp::PostureKinematics>(model);
    problem.AddSharedComputation(kinematics, {q});
    // The constraint reads the posture kinematics bound to the same q block.
    problem.AddConstraint(std::make_shared<HandAboveHeadConstraint>(model, 0.1), {q});
    problem.AddCost(std::make_shared<StayClose>(q0), {q});

    const wbp::SolveResult result = wbp::MakeSolver("slsqp")->Solve(problem);
    if (!result.ok()) {
      std::cerr << "solve failed: " << wbp::ToString(result.status) << ": " << result.message
                << "\n";
      return 1;
    }
    Eigen::VectorXd q_solution = result.x;
    q_solution.segment<4>(3).normalize();
    kinematics->UpdateFromConfiguration(q_solution);
    const wbp::KinematicsData& data = kinematics->data();
    const double dz =
        wbp::FramePose(*model, data, model->GetFrame("l_hand_grasp")).translation().z() -
        wbp::FramePose(*model, data, model->GetFrame("head_camera")).translation().z();
    std::cout << "ok clearance " << dz << "\n";
    return dz >= 0.1 - 1e-6 ? 0 : 1;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
