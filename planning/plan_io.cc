#include "planning/plan_io.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/util/file_io.h"
#include "planning/contact_geometry.h"

namespace wbp {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kUnitTolerance = 1e-6;  // quaternions and normals: | |x| - 1 | allowed
constexpr const char* kBaseQNames[] = {"base_x",  "base_y",  "base_z", "base_qw",
                                       "base_qx", "base_qy", "base_qz"};
constexpr const char* kBaseVNames[] = {"base_wx", "base_wy", "base_wz",
                                       "base_vx", "base_vy", "base_vz"};

std::string Join(const std::string& path, const std::string& key) {
  return path.empty() ? key : path + "." + key;
}
std::string At(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}
std::string Number(double x) {
  std::ostringstream s;
  s.precision(10);
  s << x;
  return s.str();
}

// Typed, path-tracking access to a JSON document; every failure names the source and the path.
class Reader {
 public:
  explicit Reader(const std::string& source) : source_(source) {}

  [[noreturn]] void Fail(const std::string& path, const std::string& what) const {
    throw std::runtime_error(source_ + ": " + (path.empty() ? "(top level)" : path) + ": " + what);
  }

  static std::string Describe(const json& value) {
    if (value.is_null()) return "null";
    if (value.is_string()) return "the string " + value.dump();
    if (value.is_number() || value.is_boolean()) return value.dump();
    return std::string("an ") + value.type_name();
  }

  const json& Object(const json& value, const std::string& path) const {
    if (!value.is_object()) Fail(path, "is " + Describe(value) + "; expected an object");
    return value;
  }
  const json& Array(const json& value, const std::string& path) const {
    if (!value.is_array()) Fail(path, "is " + Describe(value) + "; expected an array");
    return value;
  }

  // Rejects keys outside `allowed` and requires those in `required`.
  void Keys(const json& object, const std::string& path,
            std::initializer_list<const char*> required,
            std::initializer_list<const char*> optional = {}) const {
    std::set<std::string> allowed;
    for (const char* key : required) allowed.insert(key);
    for (const char* key : optional) allowed.insert(key);
    for (const auto& item : object.items()) {
      if (allowed.count(item.key()) == 0) {
        std::string list;
        for (const std::string& key : allowed) list += (list.empty() ? "" : ", ") + key;
        Fail(Join(path, item.key()), "unknown field; expected one of " + list);
      }
    }
    for (const char* key : required) {
      if (!object.contains(key)) Fail(Join(path, key), "missing");
    }
  }

  double Real(const json& value, const std::string& path) const {
    if (!value.is_number()) Fail(path, "is " + Describe(value) + "; expected a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) Fail(path, "expected a finite number");
    return x;
  }
  double NonNegative(const json& value, const std::string& path) const {
    const double x = Real(value, path);
    if (x < 0.0) Fail(path, "is " + Number(x) + "; expected a number >= 0");
    return x;
  }
  double Positive(const json& value, const std::string& path) const {
    const double x = Real(value, path);
    if (!(x > 0.0)) Fail(path, "is " + Number(x) + "; expected a number > 0");
    return x;
  }
  int Integer(const json& value, const std::string& path) const {
    if (!value.is_number_integer()) Fail(path, "is " + Describe(value) + "; expected an integer");
    return value.get<int>();
  }
  bool Bool(const json& value, const std::string& path) const {
    if (!value.is_boolean()) Fail(path, "is " + Describe(value) + "; expected true or false");
    return value.get<bool>();
  }
  std::string String(const json& value, const std::string& path) const {
    if (!value.is_string()) Fail(path, "is " + Describe(value) + "; expected a string");
    return value.get<std::string>();
  }
  Eigen::VectorXd Vector(const json& value, int size, const std::string& path) const {
    if (!value.is_array()) {
      Fail(path,
           "is " + Describe(value) + "; expected an array of " + std::to_string(size) + " numbers");
    }
    if (static_cast<int>(value.size()) != size) {
      Fail(path,
           "expected " + std::to_string(size) + " numbers, got " + std::to_string(value.size()));
    }
    Eigen::VectorXd out(size);
    for (int i = 0; i < size; ++i) out[i] = Real(value[i], At(path, i));
    return out;
  }
  Eigen::Vector3d Vec3(const json& value, const std::string& path) const {
    return Vector(value, 3, path);
  }
  std::vector<Eigen::Vector3d> Points(const json& value, const std::string& path,
                                      int expected = -1) const {
    Array(value, path);
    if (expected >= 0 && static_cast<int>(value.size()) != expected) {
      Fail(path,
           "expected " + std::to_string(expected) + " points, got " + std::to_string(value.size()));
    }
    std::vector<Eigen::Vector3d> points;
    for (std::size_t i = 0; i < value.size(); ++i) points.push_back(Vec3(value[i], At(path, i)));
    return points;
  }
  std::vector<std::string> Strings(const json& value, const std::string& path) const {
    Array(value, path);
    std::vector<std::string> out;
    for (std::size_t i = 0; i < value.size(); ++i) out.push_back(String(value[i], At(path, i)));
    return out;
  }
  Eigen::Vector3d UnitVector(const json& value, const std::string& path) const {
    const Eigen::Vector3d n = Vec3(value, path);
    if (std::abs(n.norm() - 1.0) > kUnitTolerance) {
      Fail(path, "has norm " + Number(n.norm()) + "; expected a unit vector");
    }
    return n.normalized();
  }

 private:
  const std::string& source_;
};

// "fnv1a64:" followed by 16 lower-case hex digits.
bool IsFnvHash(const std::string& hash) {
  bool ok = hash.size() == 24 && hash.rfind("fnv1a64:", 0) == 0;
  for (std::size_t i = 8; ok && i < hash.size(); ++i) {
    ok = std::isxdigit(static_cast<unsigned char>(hash[i])) && !std::isupper(hash[i]);
  }
  return ok;
}

PlanModelInfo ReadModel(const Reader& r, const json& value, const std::string& path) {
  r.Object(value, path);
  r.Keys(value, path, {"path", "resolved_path", "hash"}, {"frames_path", "frames_hash"});
  PlanModelInfo model;
  model.path = r.String(value["path"], Join(path, "path"));
  if (model.path.empty()) r.Fail(Join(path, "path"), "is empty; expected the URDF path");
  model.resolved_path = r.String(value["resolved_path"], Join(path, "resolved_path"));
  auto read_hash = [&](const char* key, bool allow_empty) {
    const std::string hash = r.String(value[key], Join(path, key));
    if (allow_empty && hash.empty()) return hash;
    if (!IsFnvHash(hash)) {
      r.Fail(Join(path, key),
             "is \"" + hash + "\"; expected \"fnv1a64:\" and 16 lower-case hex digits");
    }
    return hash;
  };
  model.hash = read_hash("hash", false);
  if (value.contains("frames_path")) {
    model.frames_path = r.String(value["frames_path"], Join(path, "frames_path"));
  }
  if (value.contains("frames_hash")) model.frames_hash = read_hash("frames_hash", true);
  if (model.frames_path.empty() != model.frames_hash.empty()) {
    r.Fail(Join(path, "frames_hash"), "frames_path and frames_hash must be given together");
  }
  return model;
}

void CheckPolygon(const Reader& r, const ContactSurface& s, const std::string& path) {
  if (s.region.size() < 3) {
    r.Fail(path, "has " + std::to_string(s.region.size()) + " points; expected at least 3");
  }
  for (std::size_t i = 0; i < s.region.size(); ++i) {
    const double off = s.normal.dot(s.region[i] - s.point);
    if (std::abs(off) > kUnitTolerance) {
      r.Fail(At(path, i), "is " + Number(off) + " m off the plane; expected a point on it");
    }
  }
  for (std::size_t i = 0; i < s.region.size(); ++i) {
    const Eigen::Vector3d& a = s.region[i];
    const Eigen::Vector3d& b = s.region[(i + 1) % s.region.size()];
    const Eigen::Vector3d& c = s.region[(i + 2) % s.region.size()];
    if ((b - a).cross(c - b).dot(s.normal) <= 0.0) {
      r.Fail(path, "turns clockwise or goes straight at point " +
                       std::to_string((i + 1) % s.region.size()) +
                       "; expected a convex polygon, counter-clockwise seen from the normal");
    }
  }
}

ContactSurface ReadSurface(const Reader& r, const json& value, const std::string& path) {
  r.Object(value, path);
  if (!value.contains("type")) r.Fail(Join(path, "type"), "missing; expected \"plane\" or \"bar\"");
  const std::string type = r.String(value["type"], Join(path, "type"));
  ContactSurface s;
  if (type == "plane") {
    r.Keys(value, path, {"type", "point", "normal"}, {"region"});
    s.type = ContactSurface::Type::kPlane;
    s.point = r.Vec3(value["point"], Join(path, "point"));
    s.normal = r.UnitVector(value["normal"], Join(path, "normal"));
    if (value.contains("region")) {
      s.region = r.Points(value["region"], Join(path, "region"));
      CheckPolygon(r, s, Join(path, "region"));
    }
  } else if (type == "bar") {
    r.Keys(value, path, {"type", "end_a", "end_b", "radius"});
    s.type = ContactSurface::Type::kBar;
    s.end_a = r.Vec3(value["end_a"], Join(path, "end_a"));
    s.end_b = r.Vec3(value["end_b"], Join(path, "end_b"));
    s.radius = r.NonNegative(value["radius"], Join(path, "radius"));
    if ((s.end_b - s.end_a).norm() == 0.0) {
      r.Fail(Join(path, "end_b"), "equals end_a; expected a bar of non-zero length");
    }
  } else {
    r.Fail(Join(path, "type"), "is \"" + type + "\"; expected \"plane\" or \"bar\"");
  }
  return s;
}

ContactModel ReadContact(const Reader& r, const json& value, const std::string& path, int version) {
  r.Object(value, path);
  r.Keys(value, path, {"name", "frame", "kind", "points_on_frame", "surface", "schedule"},
         {"friction", "grasp", "clearance", "complementarity_eps"});
  ContactModel c;
  c.name = r.String(value["name"], Join(path, "name"));
  if (c.name.empty()) r.Fail(Join(path, "name"), "is empty; expected a contact name");
  c.frame = r.String(value["frame"], Join(path, "frame"));
  const std::string kind = r.String(value["kind"], Join(path, "kind"));
  if (kind == "point") {
    c.kind = ContactModel::Kind::kPoint;
  } else if (kind == "surface") {
    c.kind = ContactModel::Kind::kSurface;
  } else if (kind == "grasp") {
    c.kind = ContactModel::Kind::kGrasp;
  } else {
    r.Fail(Join(path, "kind"), "is \"" + kind + "\"; expected \"point\", \"surface\" or \"grasp\"");
  }
  c.points_on_frame = r.Points(value["points_on_frame"], Join(path, "points_on_frame"));
  if (c.points_on_frame.empty()) r.Fail(Join(path, "points_on_frame"), "expected at least 1 point");
  if (c.kind == ContactModel::Kind::kPoint && c.points_on_frame.size() != 1) {
    r.Fail(Join(path, "points_on_frame"), "a point contact has exactly 1 point; got " +
                                              std::to_string(c.points_on_frame.size()) +
                                              " (use kind \"surface\" for several)");
  }
  c.surface = ReadSurface(r, value["surface"], Join(path, "surface"));
  if (c.kind == ContactModel::Kind::kSurface && c.surface.type != ContactSurface::Type::kPlane) {
    r.Fail(Join(path, "surface.type"), "a surface contact needs a plane");
  }
  if (c.kind != ContactModel::Kind::kGrasp && c.surface.type == ContactSurface::Type::kBar &&
      c.surface.radius == 0.0) {
    r.Fail(Join(path, "surface.radius"),
           "is 0: a point contact on a bar needs a radius (its normal); or use kind \"grasp\"");
  }
  if (c.kind == ContactModel::Kind::kGrasp) {
    if (value.contains("friction")) {
      r.Fail(Join(path, "friction"), "given for a grasp; a grasp has \"grasp\" limits instead");
    }
    if (!value.contains("grasp")) r.Fail(Join(path, "grasp"), "missing; a grasp needs its limits");
    const std::string gpath = Join(path, "grasp");
    const json& g = r.Object(value["grasp"], gpath);
    r.Keys(g, gpath, {"force_max", "torque_max"});
    c.grasp.force_max = r.NonNegative(g["force_max"], Join(gpath, "force_max"));
    c.grasp.torque_max = r.Vec3(g["torque_max"], Join(gpath, "torque_max"));
    if (c.grasp.torque_max.minCoeff() < 0.0) {
      r.Fail(Join(gpath, "torque_max"), "expected numbers >= 0");
    }
  } else {
    if (value.contains("grasp")) r.Fail(Join(path, "grasp"), "given for a non-grasp contact");
    if (!value.contains("friction")) {
      r.Fail(Join(path, "friction"), "missing; expected {\"mu\", \"cone\"[, \"edges\"]}");
    }
    const std::string fpath = Join(path, "friction");
    const json& f = r.Object(value["friction"], fpath);
    if (version >= 5) {
      r.Keys(f, fpath, {"mu", "cone"}, {"edges", "torsion"});
    } else {
      r.Keys(f, fpath, {"mu", "cone"}, {"edges"});
    }
    c.cone.mu = r.Positive(f["mu"], Join(fpath, "mu"));
    if (f.contains("torsion")) {
      if (c.kind != ContactModel::Kind::kSurface) {
        r.Fail(Join(fpath, "torsion"), "given for a point contact; only a surface contact has it");
      }
      c.cone.torsion = r.NonNegative(f["torsion"], Join(fpath, "torsion"));
    }
    const std::string cone = r.String(f["cone"], Join(fpath, "cone"));
    if (cone == "exact") {
      c.cone.type = FrictionCone::Type::kExact;
      if (f.contains("edges")) r.Fail(Join(fpath, "edges"), "only for cone \"linear\"");
    } else if (cone == "linear") {
      c.cone.type = FrictionCone::Type::kLinear;
      if (!f.contains("edges")) r.Fail(Join(fpath, "edges"), "missing; a linear cone needs it");
      c.cone.edges = r.Integer(f["edges"], Join(fpath, "edges"));
      if (c.cone.edges < 3) {
        r.Fail(Join(fpath, "edges"), "is " + std::to_string(c.cone.edges) + "; expected >= 3");
      }
    } else {
      r.Fail(Join(fpath, "cone"), "is \"" + cone + "\"; expected \"exact\" or \"linear\"");
    }
  }
  const json& schedule = value["schedule"];
  const std::string spath = Join(path, "schedule");
  if (schedule.is_string()) {
    if (schedule.get<std::string>() != "free") {
      r.Fail(spath, "is " + schedule.dump() + "; expected \"free\" or one flag per knot");
    }
    c.free_schedule = true;
  } else {
    r.Array(schedule, spath);
    for (std::size_t i = 0; i < schedule.size(); ++i) {
      c.schedule.push_back(r.Bool(schedule[i], At(spath, i)));
    }
  }
  if (value.contains("clearance")) {
    if (c.free_schedule) r.Fail(Join(path, "clearance"), "only for a scheduled contact");
    c.clearance = r.NonNegative(value["clearance"], Join(path, "clearance"));
  }
  if (value.contains("complementarity_eps")) {
    if (!c.free_schedule) r.Fail(Join(path, "complementarity_eps"), "only for schedule \"free\"");
    c.complementarity_eps =
        r.NonNegative(value["complementarity_eps"], Join(path, "complementarity_eps"));
  }
  return c;
}

PlanKnot ReadKnot(const Reader& r, const json& value, const std::string& path, int index,
                  const Plan& plan) {
  r.Object(value, path);
  const int nq = static_cast<int>(plan.q_names.size());
  const int nv = static_cast<int>(plan.v_names.size());
  if (index == 0) {
    r.Keys(value, path,
           {"t", "q", "v", "com", "com_velocity", "com_acceleration", "angular_momentum",
            "angular_momentum_rate", "contacts"});
  } else {
    r.Keys(value, path,
           {"t", "h", "q", "v", "com", "com_velocity", "com_acceleration", "angular_momentum",
            "angular_momentum_rate", "contacts"});
  }
  PlanKnot k;
  k.t = r.Real(value["t"], Join(path, "t"));
  if (index > 0) {
    k.h = r.Positive(value["h"], Join(path, "h"));
    const double t_prev = plan.knots[index - 1].t;
    if (!(k.t > t_prev)) {
      r.Fail(Join(path, "t"), "is " + Number(k.t) + ", not after knots[" +
                                  std::to_string(index - 1) + "].t = " + Number(t_prev) +
                                  "; expected increasing times");
    }
    if (std::abs(k.t - t_prev - k.h) > 1e-9 * (1.0 + std::abs(k.t))) {
      r.Fail(Join(path, "h"), "is " + Number(k.h) + " but t - t_prev = " + Number(k.t - t_prev) +
                                  "; expected h[k] = t[k] - t[k-1]");
    }
  }
  k.q = r.Vector(value["q"], nq, Join(path, "q"));
  const double norm = k.q.segment<4>(3).norm();
  if (std::abs(norm - 1.0) > kUnitTolerance) {
    r.Fail(Join(path, "q") + "[3:7]", "base quaternion (w, x, y, z) has norm " + Number(norm) +
                                          "; expected a unit quaternion");
  }
  k.v = r.Vector(value["v"], nv, Join(path, "v"));
  k.com = r.Vec3(value["com"], Join(path, "com"));
  k.com_velocity = r.Vec3(value["com_velocity"], Join(path, "com_velocity"));
  k.com_acceleration = r.Vec3(value["com_acceleration"], Join(path, "com_acceleration"));
  k.angular_momentum = r.Vec3(value["angular_momentum"], Join(path, "angular_momentum"));
  k.angular_momentum_rate =
      r.Vec3(value["angular_momentum_rate"], Join(path, "angular_momentum_rate"));
  const std::string cpath = Join(path, "contacts");
  const json& contacts = r.Array(value["contacts"], cpath);
  if (contacts.size() != plan.contacts.size()) {
    r.Fail(cpath, "expected " + std::to_string(plan.contacts.size()) +
                      " contact states (one per contact), got " + std::to_string(contacts.size()));
  }
  for (std::size_t j = 0; j < contacts.size(); ++j) {
    const std::string p = At(cpath, j);
    const ContactModel& model = plan.contacts[j];
    r.Object(contacts[j], p);
    r.Keys(contacts[j], p, {"points", "force", "torque", "active"});
    PlanContactState s;
    s.points_W = r.Points(contacts[j]["points"], Join(p, "points"),
                          static_cast<int>(model.points_on_frame.size()));
    s.force_W = r.Vec3(contacts[j]["force"], Join(p, "force"));
    s.torque_W = r.Vec3(contacts[j]["torque"], Join(p, "torque"));
    s.active = r.Bool(contacts[j]["active"], Join(p, "active"));
    if (!model.free_schedule && static_cast<int>(model.schedule.size()) > index &&
        s.active != model.schedule[index]) {
      r.Fail(Join(p, "active"), std::string(s.active ? "true" : "false") + " but contacts[" +
                                    std::to_string(j) + "].schedule[" + std::to_string(index) +
                                    "] is " + (s.active ? "false" : "true"));
    }
    k.contacts.push_back(s);
  }
  return k;
}

void CheckNames(const Reader& r, const std::vector<std::string>& names,
                const std::vector<const char*>& base, const std::string& path) {
  if (names.size() < base.size()) {
    r.Fail(path, "has " + std::to_string(names.size()) +
                     " names; a floating-base model has at least " + std::to_string(base.size()));
  }
  for (std::size_t i = 0; i < base.size(); ++i) {
    if (names[i] != base[i]) {
      r.Fail(At(path, i), "is \"" + names[i] + "\"; expected \"" + base[i] +
                              "\" (plans are for floating-base models)");
    }
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (!seen.insert(names[i]).second) r.Fail(At(path, i), "duplicate name \"" + names[i] + "\"");
  }
}

ordered_json ToJson(const Eigen::VectorXd& x) {
  ordered_json out = ordered_json::array();
  for (int i = 0; i < x.size(); ++i) out.push_back(x[i]);
  return out;
}
ordered_json ToJson(const Eigen::Vector3d& x) { return ToJson(Eigen::VectorXd(x)); }
ordered_json ToJson(const std::vector<Eigen::Vector3d>& points) {
  ordered_json out = ordered_json::array();
  for (const Eigen::Vector3d& p : points) out.push_back(ToJson(p));
  return out;
}

ordered_json ContactToJson(const ContactModel& c) {
  ordered_json out;
  out["name"] = c.name;
  out["frame"] = c.frame;
  out["kind"] = ToString(c.kind);
  out["points_on_frame"] = ToJson(c.points_on_frame);
  ordered_json s;
  s["type"] = ToString(c.surface.type);
  if (c.surface.type == ContactSurface::Type::kPlane) {
    s["point"] = ToJson(c.surface.point);
    s["normal"] = ToJson(c.surface.normal);
    if (!c.surface.region.empty()) s["region"] = ToJson(c.surface.region);
  } else {
    s["end_a"] = ToJson(c.surface.end_a);
    s["end_b"] = ToJson(c.surface.end_b);
    s["radius"] = c.surface.radius;
  }
  out["surface"] = s;
  if (c.kind == ContactModel::Kind::kGrasp) {
    out["grasp"] = {{"force_max", c.grasp.force_max}, {"torque_max", ToJson(c.grasp.torque_max)}};
  } else {
    ordered_json f;
    f["mu"] = c.cone.mu;
    f["cone"] = ToString(c.cone.type);
    if (c.cone.type == FrictionCone::Type::kLinear) f["edges"] = c.cone.edges;
    if (c.cone.torsion) f["torsion"] = *c.cone.torsion;
    out["friction"] = f;
  }
  if (c.free_schedule) {
    out["schedule"] = "free";
    out["complementarity_eps"] = c.complementarity_eps;
  } else {
    out["schedule"] = ordered_json::array();
    for (const bool active : c.schedule) out["schedule"].push_back(active);
    if (c.clearance) out["clearance"] = *c.clearance;
  }
  return out;
}

// Reads the optional `multipliers` object (docs/plan_format.md).
// A periodicity record (the spec's `periodic` section, or with `name` and `knots` one of its
// `periodic` entries).
PlanPeriodicity ReadPeriodicity(const Reader& r, const json& value, const std::string& path,
                                const Plan& plan, bool entry = false) {
  r.Object(value, path);
  if (entry) {
    r.Keys(value, path, {"name", "knots", "stride", "mirror"}, {"joint_pairs"});
  } else {
    r.Keys(value, path, {"stride", "mirror"}, {"joint_pairs"});
  }
  PlanPeriodicity out;
  out.enabled = true;
  if (entry) {
    out.name = r.String(value["name"], Join(path, "name"));
    const json& knots = r.Array(value["knots"], Join(path, "knots"));
    if (knots.size() != 2) r.Fail(Join(path, "knots"), "expected [first, last]");
    out.first_knot = r.Integer(knots[0], Join(path, "knots") + "[0]");
    out.last_knot = r.Integer(knots[1], Join(path, "knots") + "[1]");
    if (out.first_knot < 0 || out.first_knot >= out.last_knot) {
      r.Fail(Join(path, "knots"), "expected 0 <= first < last, got [" +
                                      std::to_string(out.first_knot) + ", " +
                                      std::to_string(out.last_knot) + "]");
    }
  }
  out.stride = r.Vec3(value["stride"], Join(path, "stride"));
  out.mirror = r.Bool(value["mirror"], Join(path, "mirror"));
  if (value.contains("joint_pairs")) {
    const json& pairs = r.Array(value["joint_pairs"], Join(path, "joint_pairs"));
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::string p = At(Join(path, "joint_pairs"), i);
      r.Object(pairs[i], p);
      r.Keys(pairs[i], p, {"a", "b", "sign"}, {});
      PlanPeriodicity::JointPair pair;
      pair.a = r.String(pairs[i]["a"], Join(p, "a"));
      pair.b = r.String(pairs[i]["b"], Join(p, "b"));
      pair.sign = r.Real(pairs[i]["sign"], Join(p, "sign"));
      if (pair.sign != 1.0 && pair.sign != -1.0) {
        r.Fail(Join(p, "sign"), "is " + std::to_string(pair.sign) + "; expected 1 or -1");
      }
      for (const std::string& name : {pair.a, pair.b}) {
        if (std::find(plan.q_names.begin(), plan.q_names.end(), name) == plan.q_names.end()) {
          r.Fail(p, "names joint \"" + name + "\", which is not among q_names");
        }
      }
      out.joint_pairs.push_back(pair);
    }
  }
  if (!out.mirror && !out.joint_pairs.empty()) {
    r.Fail(Join(path, "joint_pairs"), "given without mirror; expected mirror: true");
  }
  return out;
}

ordered_json PeriodicityToJson(const PlanPeriodicity& periodicity, bool entry) {
  ordered_json out;
  if (entry) {
    out["name"] = periodicity.name;
    out["knots"] = {periodicity.first_knot, periodicity.last_knot};
  }
  out["stride"] = ToJson(periodicity.stride);
  out["mirror"] = periodicity.mirror;
  if (!periodicity.joint_pairs.empty()) {
    out["joint_pairs"] = ordered_json::array();
    for (const PlanPeriodicity::JointPair& pair : periodicity.joint_pairs) {
      out["joint_pairs"].push_back({{"a", pair.a}, {"b", pair.b}, {"sign", pair.sign}});
    }
  }
  return out;
}

PlanMultipliers ReadMultipliers(const Reader& r, const json& value) {
  const std::string path = "multipliers";
  r.Object(value, path);
  r.Keys(value, path, {"structure", "constraints", "quaternions", "lower_bounds", "upper_bounds"});
  PlanMultipliers m;
  m.structure = r.String(value["structure"], Join(path, "structure"));
  if (!IsFnvHash(m.structure)) {
    r.Fail(Join(path, "structure"),
           "is \"" + m.structure + "\"; expected \"fnv1a64:\" and 16 lower-case hex digits");
  }
  auto vector = [&](const char* key) {
    const std::string p = Join(path, key);
    const json& a = r.Array(value[key], p);
    return r.Vector(a, static_cast<int>(a.size()), p);
  };
  m.constraints = vector("constraints");
  m.quaternions = vector("quaternions");
  m.lower_bounds = vector("lower_bounds");
  m.upper_bounds = vector("upper_bounds");
  if (m.upper_bounds.size() != m.lower_bounds.size()) {
    r.Fail(Join(path, "upper_bounds"), "expected " + std::to_string(m.lower_bounds.size()) +
                                           " numbers (as lower_bounds), got " +
                                           std::to_string(m.upper_bounds.size()));
  }
  for (const char* key : {"lower_bounds", "upper_bounds"}) {
    const Eigen::VectorXd& z = key[0] == 'l' ? m.lower_bounds : m.upper_bounds;
    for (int i = 0; i < z.size(); ++i) {
      if (z[i] < 0.0) r.Fail(At(Join(path, key), i), "is " + Number(z[i]) + "; expected >= 0");
    }
  }
  return m;
}

}  // namespace

Plan ParsePlanJson(const std::string& json_text, const std::string& source_name) {
  const Reader r(source_name);
  json doc;
  try {
    doc = json::parse(json_text);
  } catch (const json::exception& e) {  // parse errors, and number overflow (1e999)
    throw std::runtime_error(source_name + ": malformed JSON: " + e.what());
  }
  r.Object(doc, "");
  if (!doc.contains("format")) r.Fail("format", "missing; expected \"wbp-plan\"");
  const std::string format = r.String(doc["format"], "format");
  if (format != kPlanFormatName) {
    r.Fail("format", "is \"" + format + "\"; expected \"" + kPlanFormatName + "\"");
  }
  if (!doc.contains("version")) r.Fail("version", "missing");
  Plan plan;
  plan.version = r.Integer(doc["version"], "version");
  if (plan.version < 1 || plan.version > kPlanFormatVersion) {
    r.Fail("version", "unknown version " + std::to_string(plan.version) +
                          "; this wbp reads versions 1 to " + std::to_string(kPlanFormatVersion));
  }
  if (plan.version >= 6) {
    r.Keys(doc, "", {"format", "version", "model", "q_names", "v_names", "contacts", "knots"},
           {"spec", "time_bounds", "tolerances", "collision_pairs", "periodic",
            "periodic_constraints", "solver", "multipliers", "other_blocks"});
  } else if (plan.version >= 4) {
    r.Keys(doc, "", {"format", "version", "model", "q_names", "v_names", "contacts", "knots"},
           {"spec", "time_bounds", "tolerances", "collision_pairs", "periodic",
            "periodic_constraints", "solver", "multipliers"});
  } else if (plan.version == 3) {
    r.Keys(doc, "", {"format", "version", "model", "q_names", "v_names", "contacts", "knots"},
           {"spec", "time_bounds", "tolerances", "collision_pairs", "periodic", "solver",
            "multipliers"});
  } else if (plan.version == 2) {
    r.Keys(doc, "", {"format", "version", "model", "q_names", "v_names", "contacts", "knots"},
           {"spec", "time_bounds", "tolerances", "collision_pairs", "solver", "multipliers"});
  } else {
    r.Keys(doc, "", {"format", "version", "model", "q_names", "v_names", "contacts", "knots"},
           {"spec", "time_bounds", "tolerances", "collision_pairs", "solver"});
  }
  plan.model = ReadModel(r, doc["model"], "model");
  if (doc.contains("spec")) plan.spec_yaml = r.String(doc["spec"], "spec");
  plan.q_names = r.Strings(doc["q_names"], "q_names");
  plan.v_names = r.Strings(doc["v_names"], "v_names");
  CheckNames(r, plan.q_names,
             std::vector<const char*>(std::begin(kBaseQNames), std::end(kBaseQNames)), "q_names");
  CheckNames(r, plan.v_names,
             std::vector<const char*>(std::begin(kBaseVNames), std::end(kBaseVNames)), "v_names");
  if (plan.q_names.size() != plan.v_names.size() + 1) {
    r.Fail("v_names", "has " + std::to_string(plan.v_names.size()) + " names for " +
                          std::to_string(plan.q_names.size()) +
                          " q_names; expected one fewer (the quaternion)");
  }
  if (doc.contains("time_bounds")) {
    const json& tb = r.Object(doc["time_bounds"], "time_bounds");
    r.Keys(tb, "time_bounds", {}, {"h_min", "h_max", "duration_min", "duration_max"});
    PlanTimeBounds& b = plan.time_bounds;
    if (tb.contains("h_min")) b.h_min = r.NonNegative(tb["h_min"], "time_bounds.h_min");
    if (tb.contains("h_max")) b.h_max = r.Positive(tb["h_max"], "time_bounds.h_max");
    if (tb.contains("duration_min")) {
      b.duration_min = r.NonNegative(tb["duration_min"], "time_bounds.duration_min");
    }
    if (tb.contains("duration_max")) {
      b.duration_max = r.Positive(tb["duration_max"], "time_bounds.duration_max");
    }
    if (b.h_min > b.h_max) r.Fail("time_bounds.h_max", "is below h_min");
    if (b.duration_min > b.duration_max)
      r.Fail("time_bounds.duration_max", "is below duration_min");
  }
  if (doc.contains("tolerances")) {
    const json& tol = r.Object(doc["tolerances"], "tolerances");
    r.Keys(tol, "tolerances", {"feasibility"});
    plan.tolerances.feasibility = r.Positive(tol["feasibility"], "tolerances.feasibility");
  }
  const json& contacts = r.Array(doc["contacts"], "contacts");
  std::set<std::string> names;
  for (std::size_t j = 0; j < contacts.size(); ++j) {
    plan.contacts.push_back(ReadContact(r, contacts[j], At("contacts", j), plan.version));
    if (!names.insert(plan.contacts.back().name).second) {
      r.Fail(At("contacts", j) + ".name",
             "duplicate contact name \"" + plan.contacts.back().name + "\"");
    }
  }
  if (doc.contains("collision_pairs")) {
    const json& pairs = r.Array(doc["collision_pairs"], "collision_pairs");
    for (std::size_t i = 0; i < pairs.size(); ++i) {
      const std::string p = At("collision_pairs", i);
      r.Object(pairs[i], p);
      r.Keys(pairs[i], p, {"a", "b", "min_distance"}, {"between_knots"});
      PlanCollisionPair pair;
      pair.geometry_a = r.String(pairs[i]["a"], Join(p, "a"));
      pair.geometry_b = r.String(pairs[i]["b"], Join(p, "b"));
      pair.min_distance = r.NonNegative(pairs[i]["min_distance"], Join(p, "min_distance"));
      if (pairs[i].contains("between_knots")) {
        const std::string f = Join(p, "between_knots");
        const json& fractions = r.Array(pairs[i]["between_knots"], f);
        for (std::size_t j = 0; j < fractions.size(); ++j) {
          const double alpha = r.NonNegative(fractions[j], At(f, j));
          if (!(alpha > 0.0 && alpha < 1.0)) {
            r.Fail(At(f, j), "is " + std::to_string(alpha) + "; expected a fraction in (0, 1)");
          }
          pair.between_knots.push_back(alpha);
        }
      }
      plan.collision_pairs.push_back(pair);
    }
  }
  if (doc.contains("periodic")) {
    plan.periodicity = ReadPeriodicity(r, doc["periodic"], "periodic", plan);
  }
  if (doc.contains("periodic_constraints")) {
    const json& entries = r.Array(doc["periodic_constraints"], "periodic_constraints");
    for (std::size_t i = 0; i < entries.size(); ++i) {
      plan.periodic_constraints.push_back(
          ReadPeriodicity(r, entries[i], At("periodic_constraints", i), plan, true));
    }
  }
  const json& knots = r.Array(doc["knots"], "knots");
  if (knots.empty()) r.Fail("knots", "is empty; expected at least 1 knot");
  for (std::size_t j = 0; j < plan.contacts.size(); ++j) {
    const ContactModel& c = plan.contacts[j];
    if (!c.free_schedule && c.schedule.size() != knots.size()) {
      r.Fail(At("contacts", j) + ".schedule", "expected " + std::to_string(knots.size()) +
                                                  " flags (one per knot), got " +
                                                  std::to_string(c.schedule.size()));
    }
  }
  for (std::size_t k = 0; k < knots.size(); ++k) {
    plan.knots.push_back(ReadKnot(r, knots[k], At("knots", k), static_cast<int>(k), plan));
  }
  for (std::size_t i = 0; i < plan.periodic_constraints.size(); ++i) {
    if (plan.periodic_constraints[i].last_knot >= plan.num_knots()) {
      r.Fail(At("periodic_constraints", i) + ".knots",
             "names knot " + std::to_string(plan.periodic_constraints[i].last_knot) +
                 "; the plan has " + std::to_string(plan.num_knots()) + " knots");
    }
  }
  if (doc.contains("solver")) {
    const json& s = r.Object(doc["solver"], "solver");
    r.Keys(s, "solver",
           {"backend", "status", "solved", "iterations", "time_seconds", "worst_violation"});
    plan.solver.backend = r.String(s["backend"], "solver.backend");
    plan.solver.status = r.String(s["status"], "solver.status");
    plan.solver.solved = r.Bool(s["solved"], "solver.solved");
    plan.solver.iterations = r.Integer(s["iterations"], "solver.iterations");
    plan.solver.time_seconds = r.NonNegative(s["time_seconds"], "solver.time_seconds");
    plan.solver.worst_violation = r.NonNegative(s["worst_violation"], "solver.worst_violation");
  }
  if (doc.contains("multipliers")) plan.multipliers = ReadMultipliers(r, doc["multipliers"]);
  if (doc.contains("other_blocks")) {
    const json& blocks = r.Array(doc["other_blocks"], "other_blocks");
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const std::string p = At("other_blocks", i);
      r.Object(blocks[i], p);
      r.Keys(blocks[i], p, {"name", "values"}, {});
      PlanBlockValues block;
      block.name = r.String(blocks[i]["name"], Join(p, "name"));
      if (block.name.empty()) r.Fail(Join(p, "name"), "is empty; expected a block name");
      const json& values = r.Array(blocks[i]["values"], Join(p, "values"));
      block.values = r.Vector(values, static_cast<int>(values.size()), Join(p, "values"));
      plan.other_blocks.push_back(std::move(block));
    }
  }
  return plan;
}

Plan ReadPlanFile(const std::string& path, const PlanReadOptions& options) {
  return ParsePlanJson(ReadInputFile(path, "plan file (JSON)", options.max_bytes), path);
}

std::string PlanToJson(const Plan& plan) {
  ordered_json doc;
  doc["format"] = kPlanFormatName;
  doc["version"] = kPlanFormatVersion;
  ordered_json model;
  model["path"] = plan.model.path;
  model["resolved_path"] = plan.model.resolved_path;
  model["hash"] = plan.model.hash;
  if (!plan.model.frames_path.empty() || !plan.model.frames_hash.empty()) {
    model["frames_path"] = plan.model.frames_path;
    model["frames_hash"] = plan.model.frames_hash;
  }
  doc["model"] = model;
  doc["spec"] = plan.spec_yaml;
  doc["q_names"] = plan.q_names;
  doc["v_names"] = plan.v_names;
  ordered_json bounds = ordered_json::object();
  const PlanTimeBounds& b = plan.time_bounds;
  if (b.h_min != 0.0) bounds["h_min"] = b.h_min;
  if (std::isfinite(b.h_max)) bounds["h_max"] = b.h_max;
  if (b.duration_min != 0.0) bounds["duration_min"] = b.duration_min;
  if (std::isfinite(b.duration_max)) bounds["duration_max"] = b.duration_max;
  doc["time_bounds"] = bounds;
  doc["tolerances"] = {{"feasibility", plan.tolerances.feasibility}};
  doc["contacts"] = ordered_json::array();
  for (const ContactModel& c : plan.contacts) doc["contacts"].push_back(ContactToJson(c));
  doc["collision_pairs"] = ordered_json::array();
  for (const PlanCollisionPair& pair : plan.collision_pairs) {
    ordered_json out = {
        {"a", pair.geometry_a}, {"b", pair.geometry_b}, {"min_distance", pair.min_distance}};
    if (!pair.between_knots.empty()) out["between_knots"] = pair.between_knots;
    doc["collision_pairs"].push_back(out);
  }
  if (plan.periodicity.enabled) doc["periodic"] = PeriodicityToJson(plan.periodicity, false);
  if (!plan.periodic_constraints.empty()) {
    doc["periodic_constraints"] = ordered_json::array();
    for (const PlanPeriodicity& p : plan.periodic_constraints) {
      doc["periodic_constraints"].push_back(PeriodicityToJson(p, true));
    }
  }
  doc["knots"] = ordered_json::array();
  for (std::size_t k = 0; k < plan.knots.size(); ++k) {
    const PlanKnot& knot = plan.knots[k];
    ordered_json out;
    out["t"] = knot.t;
    if (k > 0) out["h"] = knot.h;
    out["q"] = ToJson(knot.q);
    out["v"] = ToJson(knot.v);
    out["com"] = ToJson(knot.com);
    out["com_velocity"] = ToJson(knot.com_velocity);
    out["com_acceleration"] = ToJson(knot.com_acceleration);
    out["angular_momentum"] = ToJson(knot.angular_momentum);
    out["angular_momentum_rate"] = ToJson(knot.angular_momentum_rate);
    out["contacts"] = ordered_json::array();
    for (const PlanContactState& s : knot.contacts) {
      out["contacts"].push_back({{"points", ToJson(s.points_W)},
                                 {"force", ToJson(s.force_W)},
                                 {"torque", ToJson(s.torque_W)},
                                 {"active", s.active}});
    }
    doc["knots"].push_back(out);
  }
  doc["solver"] = {{"backend", plan.solver.backend},
                   {"status", plan.solver.status},
                   {"solved", plan.solver.solved},
                   {"iterations", plan.solver.iterations},
                   {"time_seconds", plan.solver.time_seconds},
                   {"worst_violation", plan.solver.worst_violation}};
  if (!plan.multipliers.empty()) {
    const PlanMultipliers& m = plan.multipliers;
    doc["multipliers"] = {{"structure", m.structure},
                          {"constraints", ToJson(m.constraints)},
                          {"quaternions", ToJson(m.quaternions)},
                          {"lower_bounds", ToJson(m.lower_bounds)},
                          {"upper_bounds", ToJson(m.upper_bounds)}};
  }
  if (!plan.other_blocks.empty()) {
    ordered_json blocks = ordered_json::array();
    for (const PlanBlockValues& block : plan.other_blocks) {
      blocks.push_back({{"name", block.name}, {"values", ToJson(block.values)}});
    }
    doc["other_blocks"] = std::move(blocks);
  }
  std::string text;
  try {
    text = doc.dump(1) + "\n";
  } catch (const json::type_error& e) {  // 316: a name that is not UTF-8
    throw std::runtime_error(std::string("plan to write: a name (model, frame, contact or ") +
                             "constraint) is not valid UTF-8 (" + e.what() + ")");
  }
  // What we write must read back: the same strict reader validates it (NaN becomes null and is
  // caught here, as are wrong sizes).
  ParsePlanJson(text, "plan to write");
  return text;
}

void WritePlanFile(const Plan& plan, const std::string& path) {
  WriteFileAtomically(path, PlanToJson(plan), "plan file");
}

}  // namespace wbp
