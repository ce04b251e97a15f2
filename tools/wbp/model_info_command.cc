// `wbp model-info`: prints what the loader made of a URDF.
#include <CLI/CLI.hpp>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "tools/wbp/commands.h"
#include "tools/wbp/model_arguments.h"

namespace wbp::cli {
namespace {

struct ModelInfoArguments {
  ModelArguments model;
  bool json = false;
};

std::string JointTypeName(const Body& body) {
  switch (body.joint_type) {
    case JointType::kRevolute:
      return std::isinf(body.limits.lower) && std::isinf(body.limits.upper) ? "continuous"
                                                                            : "revolute";
    case JointType::kPrismatic:
      return "prismatic";
    case JointType::kFloating:
      return "floating";
    case JointType::kFixed:
      return "fixed";
  }
  return "?";
}

std::string FrameKindName(Frame::Kind kind) {
  switch (kind) {
    case Frame::Kind::kBody:
      return "body";
    case Frame::Kind::kMergedLink:
      return "merged link";
    case Frame::Kind::kUrdfFrame:
      return "urdf frame";
    case Frame::Kind::kUser:
      return "frames file";
  }
  return "?";
}

// JSON cannot hold infinity: absent limits are null.
nlohmann::json Limit(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

std::string LimitText(double value) {
  if (!std::isfinite(value)) return value > 0 ? "inf" : "-inf";
  std::ostringstream out;
  out << value;
  return out.str();
}

// A mimic joint as JSON ({joint, multiplier, offset}), null for an independent joint.
nlohmann::ordered_json Mimic(const Model& model, const Body& body) {
  if (!body.is_mimic()) return nullptr;
  return {{"joint", model.bodies[body.mimic_source].joint_name},
          {"multiplier", body.mimic_multiplier},
          {"offset", body.mimic_offset}};
}

void PrintJson(const Model& model, const std::vector<std::string>& warnings) {
  nlohmann::ordered_json out;
  out["name"] = model.name;
  out["floating_base"] = model.floating_base;
  out["nq"] = model.nq;
  out["nv"] = model.nv;
  out["total_mass"] = model.total_mass;
  out["bodies"] = nlohmann::ordered_json::array();
  out["joints"] = nlohmann::ordered_json::array();
  for (const Body& body : model.bodies) {
    out["bodies"].push_back({{"name", body.name},
                             {"parent", body.parent >= 0 ? model.bodies[body.parent].name : ""},
                             {"mass", body.inertia.mass},
                             {"collisions", body.collisions.size()}});
    if (body.joint_type != JointType::kRevolute && body.joint_type != JointType::kPrismatic) {
      continue;
    }
    out["joints"].push_back({{"name", body.joint_name},
                             {"type", JointTypeName(body)},
                             {"body", body.name},
                             {"idx_q", body.idx_q},
                             {"idx_v", body.idx_v},
                             {"axis", {body.axis_B.x(), body.axis_B.y(), body.axis_B.z()}},
                             {"mimic", Mimic(model, body)},
                             {"lower", Limit(body.limits.lower)},
                             {"upper", Limit(body.limits.upper)},
                             {"velocity", Limit(body.limits.velocity)},
                             {"effort", Limit(body.limits.effort)}});
  }
  out["frames"] = nlohmann::ordered_json::array();
  for (const Frame& frame : model.frames) {
    out["frames"].push_back({{"name", frame.name},
                             {"body", model.bodies[frame.body].name},
                             {"kind", FrameKindName(frame.kind)}});
  }
  out["warnings"] = warnings;
  std::cout << out.dump(2) << "\n";
}

void PrintText(const Model& model, const std::vector<std::string>& warnings) {
  std::cout << "model " << model.name << ": " << (model.floating_base ? "floating" : "fixed")
            << " base, nq = " << model.nq << ", nv = " << model.nv
            << ", total mass = " << std::setprecision(10) << model.total_mass << " kg\n";
  std::cout << "\nbodies (" << model.num_bodies() << "):\n";
  for (const Body& body : model.bodies) {
    std::cout << "  " << body.name << "  parent "
              << (body.parent >= 0 ? model.bodies[body.parent].name : "world") << ", mass "
              << body.inertia.mass << " kg, " << body.collisions.size() << " collision shapes\n";
  }
  std::cout << "\njoints (" << (model.floating_base ? model.nv - 6 : model.nv)
            << " with a coordinate, " << model.mimic_bodies.size() << " mimic):\n";
  for (const Body& body : model.bodies) {
    if (body.joint_type != JointType::kRevolute && body.joint_type != JointType::kPrismatic) {
      continue;
    }
    if (body.is_mimic()) {
      const Body& source = model.bodies[body.mimic_source];
      std::cout << "  " << body.joint_name << "  " << JointTypeName(body) << " -> " << body.name
                << ", mimics " << source.joint_name << ": q = " << body.mimic_multiplier << " q["
                << source.idx_q << "] + " << body.mimic_offset << " (no coordinate)\n";
      continue;
    }
    std::cout << "  " << body.joint_name << "  " << JointTypeName(body) << " -> " << body.name
              << ", q[" << body.idx_q << "], limits [" << LimitText(body.limits.lower) << ", "
              << LimitText(body.limits.upper) << "], velocity " << LimitText(body.limits.velocity)
              << ", effort " << LimitText(body.limits.effort) << "\n";
  }
  std::cout << "\nframes (" << model.num_frames() - model.num_bodies() << " besides the bodies):\n";
  for (const Frame& frame : model.frames) {
    if (frame.kind == Frame::Kind::kBody) continue;
    std::cout << "  " << frame.name << "  on " << model.bodies[frame.body].name << " ("
              << FrameKindName(frame.kind) << ")\n";
  }
  std::cout << "\nwarnings (" << warnings.size() << "):\n";
  for (const std::string& warning : warnings) std::cout << "  " << warning << "\n";
}

}  // namespace

void AddModelInfoCommand(CLI::App& app) {
  auto arguments = std::make_shared<ModelInfoArguments>();
  CLI::App* command = app.add_subcommand(
      "model-info",
      "Show the bodies, joints (type, limits), frames, nq/nv, total mass and loader "
      "warnings of a robot model");
  AddModelArguments(*command, arguments->model);
  command->add_flag("--json", arguments->json, "Print JSON instead of text");
  command->callback([arguments]() {
    std::vector<std::string> warnings;
    const Model model =
        LoadUrdfModel(arguments->model.urdf_path, ToLoadOptions(arguments->model), &warnings);
    if (arguments->json) {
      PrintJson(model, warnings);
    } else {
      PrintText(model, warnings);
    }
  });
}

}  // namespace wbp::cli
