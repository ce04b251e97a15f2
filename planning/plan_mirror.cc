#include "planning/plan_mirror.h"

#include <cstdio>
#include <map>
#include <stdexcept>
#include <string>

namespace wbp {
namespace {

std::string Short(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2g", value);
  return buffer;
}

}  // namespace

SagittalMirror SagittalMirrorOf(const PlanPeriodicity& periodic, const Model& model) {
  const std::map<std::string, int> joint_body = model.CoordinateJoints();
  SagittalMirror mirror;
  for (const PlanPeriodicity::JointPair& pair : periodic.joint_pairs) {
    const auto a = joint_body.find(pair.a), b = joint_body.find(pair.b);
    if (a == joint_body.end() || b == joint_body.end()) {
      throw std::runtime_error("plan: periodic.joint_pairs names joint '" +
                               (a == joint_body.end() ? pair.a : pair.b) +
                               "', which has no coordinate in model '" + model.name + "'");
    }
    mirror.partner[a->second] = {b->second, pair.sign};
    mirror.partner[b->second] = {a->second, pair.sign};
  }
  return mirror;
}

std::string MirrorAsymmetryNote(const PlanPeriodicity& periodic, const Model& model) {
  if (!periodic.mirror || !model.floating_base) return "";
  const MirrorSymmetryDefect defect =
      MeasureMirrorSymmetryDefect(model, SagittalMirrorOf(periodic, model));
  if (defect.symmetric()) return "";
  const std::string entry = periodic.name.empty() ? "periodic" : "periodic '" + periodic.name + "'";
  return entry + ": model '" + model.name +
         "' is not mirror symmetric under mirror.joints (mirrored states: CoM off by up to " +
         Short(defect.com) + " m, angular momentum by " + Short(defect.angular_momentum) +
         " kg m^2/s): its rows relate q, v and the CoM velocity, not the CoM and the angular "
         "momentum, and the plan's mirror image is a motion of the model only up to that defect "
         "(a full stride without mirror is exact; a pair missing from mirror.joints or a wrong "
         "sign shows the same way)";
}

}  // namespace wbp
